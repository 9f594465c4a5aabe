mrmp_add_test(experiments_sweep_config_test SOURCES sweep_config_test.cpp
              LIBS mrmp::experiments mrmp::envs)
mrmp_add_test(experiments_series_schedule_test SOURCES series_schedule_test.cpp
              LIBS mrmp::experiments)
mrmp_add_test(experiments_results_file_test SOURCES results_file_test.cpp
              LIBS mrmp::experiments mrmp::envs)
mrmp_add_test(experiments_sweep_runner_test SOURCES sweep_runner_test.cpp
              LIBS mrmp::experiments mrmp::envs)
add_dependencies(experiments_sweep_runner_test mrmp_cli)
mrmp_add_test(experiments_report_test SOURCES report_test.cpp LIBS mrmp::experiments mrmp::envs)
add_dependencies(experiments_report_test mrmp_cli)
# A sweep as a Slurm job array on a single-node cluster the script starts (skips without Slurm).
add_test(NAME slurm_campaign
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/slurm-test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(slurm_campaign PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 PROCESSORS 2)
mrmp_add_test(experiments_hostile_results_test SOURCES hostile_results_test.cpp
              LIBS mrmp::experiments mrmp::envs)
add_dependencies(experiments_hostile_results_test mrmp_cli)
mrmp_add_test(experiments_report_paper_test SOURCES report_paper_test.cpp
              LIBS mrmp::experiments mrmp::envs)
add_dependencies(experiments_report_paper_test mrmp_cli)
mrmp_add_test(experiments_report_ompl_log_test SOURCES report_ompl_log_test.cpp
              LIBS mrmp::experiments mrmp::envs)
add_dependencies(experiments_report_ompl_log_test mrmp_cli)
mrmp_add_test(experiments_report_table2_test SOURCES report_table2_test.cpp
              LIBS mrmp::experiments mrmp::envs)
mrmp_add_test(experiments_sweep_problems_test SOURCES sweep_problems_test.cpp
              LIBS mrmp::experiments mrmp::envs)
