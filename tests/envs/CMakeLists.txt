mrmp_add_test(envs_movingai_test SOURCES movingai_test.cpp LIBS mrmp::envs)
mrmp_add_test(envs_map_generator_test SOURCES map_generator_test.cpp LIBS mrmp::envs)
