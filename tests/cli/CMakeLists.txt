mrmp_add_test(cli_generate_test SOURCES generate_test.cpp LIBS mrmp::envs)
add_dependencies(cli_generate_test mrmp_cli)
