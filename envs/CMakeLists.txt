mrmp_add_library(envs
  SOURCES movingai.cpp map_generator.cpp robot_body.cpp workspace.cpp
          fcl_geometric_model.cpp lattice_conflict_checker.cpp
  DEPS mrmp::core mrmp::geometry mrmp::roadmaps)
