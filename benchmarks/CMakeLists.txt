# Benchmarks: not part of the test suite. Run them from the build folder:
#   build/benchmarks/study_sample            (the study's sample; needs ../shared)
#   build/benchmarks/micro_benchmarks        (Google Benchmark)
find_package(benchmark REQUIRED)

add_executable(study_sample study_sample.cpp)
target_link_libraries(study_sample PRIVATE mrmp::envs mrmp::solvers mrmp::experiments mrmp::warnings)
target_compile_definitions(study_sample PRIVATE MRMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(micro_benchmarks micro.cpp)
target_link_libraries(micro_benchmarks PRIVATE mrmp::envs mrmp::solvers benchmark::benchmark
                                               mrmp::warnings)

# build/benchmarks/betweenness_bench [--maps DIR]   (BC speed targets; needs the study's maps)
add_executable(betweenness_bench betweenness.cpp)
target_link_libraries(betweenness_bench PRIVATE mrmp::analysis mrmp::envs mrmp::warnings)
target_compile_definitions(betweenness_bench PRIVATE MRMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# build/benchmarks/topology_classes [--maps DIR] [--resolution R]   (classifier vs the study)
add_executable(topology_classes topology_classes.cpp)
target_link_libraries(topology_classes PRIVATE mrmp::analysis mrmp::envs mrmp::experiments
                                               mrmp::warnings)
target_compile_definitions(topology_classes PRIVATE MRMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# build/benchmarks/peer_table [--movingai DIR] [--solvers "cbs;pbs"] ...   (issue 13's peer table;
# see benchmarks/README.md)
add_executable(peer_table peer_table.cpp)
target_link_libraries(peer_table PRIVATE mrmp::envs mrmp::solvers mrmp::experiments mrmp::warnings)
target_compile_definitions(peer_table PRIVATE MRMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
