add_executable(mrmp_cli main.cpp process_info.cpp number_checks.cpp grid_options.cpp problem_options.cpp cmd_generate.cpp cmd_roadmap.cpp
                        cmd_solve.cpp cmd_validate.cpp cmd_experiment.cpp cmd_merge.cpp
                        cmd_report.cpp cmd_render.cpp cmd_recommend.cpp)
set_target_properties(mrmp_cli PROPERTIES OUTPUT_NAME mrmp RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_include_directories(mrmp_cli PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(mrmp_cli PRIVATE mrmp::envs mrmp::roadmaps mrmp::solvers mrmp::experiments mrmp::viz CLI11::CLI11
                                       nlohmann_json::nlohmann_json mrmp::warnings)
# mrmp topology: betweenness centrality and topology classes
target_sources(mrmp_cli PRIVATE cmd_topology.cpp)
target_link_libraries(mrmp_cli PRIVATE mrmp::analysis)
install(TARGETS mrmp_cli RUNTIME DESTINATION bin)
