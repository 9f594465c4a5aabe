mrmp_add_test(envs_movingai_test SOURCES movingai_test.cpp LIBS mrmp::envs)
mrmp_add_test(envs_map_generator_test SOURCES map_generator_test.cpp LIBS mrmp::envs)
mrmp_add_test(envs_mesh_workspace_test SOURCES mesh_workspace_test.cpp LIBS mrmp::envs)
mrmp_add_test(envs_lattice_conflict_checker_test SOURCES lattice_conflict_checker_test.cpp
              LIBS mrmp::envs)
mrmp_add_test(envs_roadmap_conflict_checker_test SOURCES roadmap_conflict_checker_test.cpp LIBS mrmp::envs)
mrmp_add_test(envs_problem_file_test SOURCES problem_file_test.cpp LIBS mrmp::envs mrmp::solvers)
mrmp_add_test(envs_problem_generator_test SOURCES problem_generator_test.cpp LIBS mrmp::envs yaml-cpp)
mrmp_add_test(envs_plan_formats_test SOURCES plan_formats_test.cpp LIBS mrmp::envs mrmp::solvers)
