mrmp_add_library(solvers
  SOURCES distance_table.cpp constraint_table.cpp space_time_astar.cpp sipp.cpp reservation.cpp
          conflict_avoidance_table.cpp team_view.cpp solver_common.cpp cbs_solver.cpp mdd.cpp cbs_heuristic.cpp corridor_reasoning.cpp rectangle_reasoning.cpp priority_search.cpp priority_solvers.cpp
          pp_solver.cpp solver_registry.cpp
  DEPS mrmp::core)
