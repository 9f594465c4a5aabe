mrmp_add_test(cli_generate_test SOURCES generate_test.cpp LIBS mrmp::envs)
add_dependencies(cli_generate_test mrmp_cli)
mrmp_add_test(cli_solve_test SOURCES solve_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(cli_solve_test mrmp_cli)
mrmp_add_test(cli_hostile_inputs_test SOURCES hostile_inputs_test.cpp
              LIBS nlohmann_json::nlohmann_json)
add_dependencies(cli_hostile_inputs_test mrmp_cli)
mrmp_add_test(cli_hostile_geometry_test SOURCES hostile_geometry_test.cpp)
add_dependencies(cli_hostile_geometry_test mrmp_cli)
