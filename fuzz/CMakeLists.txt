# libFuzzer targets (MRMP_FUZZ=ON, clang): one per input format. scripts/fuzz.sh builds and runs
# them seeded from tests/corpus/<format>/.

# mrmp_add_fuzzer(<name> LIBS ...): fuzz/<name>.cpp linked with libFuzzer's main.
function(mrmp_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} mrmp::warnings)
  target_compile_definitions(${name} PRIVATE MRMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

mrmp_add_fuzzer(map_fuzzer LIBS mrmp::envs)
mrmp_add_fuzzer(scen_fuzzer LIBS mrmp::envs)
mrmp_add_fuzzer(problem_fuzzer LIBS mrmp::envs yaml-cpp)
mrmp_add_fuzzer(urdf_fuzzer LIBS mrmp::robots)
mrmp_add_fuzzer(plan_fuzzer LIBS mrmp::envs nlohmann_json::nlohmann_json)
mrmp_add_fuzzer(csv_fuzzer LIBS mrmp::experiments)

add_custom_target(mrmp_fuzzers DEPENDS map_fuzzer scen_fuzzer problem_fuzzer urdf_fuzzer
                                       plan_fuzzer csv_fuzzer)
