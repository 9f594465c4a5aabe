mrmp_add_library(experiments
  SOURCES csv_table.cpp sweep_config.cpp sweep_problems.cpp series_schedule.cpp result_row.cpp
          results_file.cpp child_process.cpp instance_runner.cpp provenance.cpp sweep_runner.cpp results_merge.cpp
          map_topology.cpp svg_plot.cpp report_data.cpp report_figures.cpp report_index.cpp
          report_ompl_log.cpp report.cpp advice_data.cpp
  DEPS mrmp::core mrmp::envs mrmp::solvers mrmp::analysis
  PRIVATE_DEPS yaml-cpp)
# The git revision of result rows is read at run time from this source tree (see provenance.hpp).
target_compile_definitions(mrmp_experiments PRIVATE MRMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
