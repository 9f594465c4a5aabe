mrmp_add_test(solvers_contract_test SOURCES solver_contract_test.cpp LIBS mrmp::envs mrmp::solvers)
mrmp_add_test(solvers_study_sample_test SOURCES study_sample_test.cpp LIBS mrmp::envs mrmp::solvers mrmp::experiments)
mrmp_add_test(solvers_space_time_astar_test SOURCES space_time_astar_test.cpp LIBS mrmp::solvers)
mrmp_add_test(solvers_team_view_test SOURCES team_view_test.cpp LIBS mrmp::envs mrmp::solvers)
