# MovingAI maps and scenarios, and their generators: the core only (no FCL, OMPL or YAML).
mrmp_add_library(movingai
  FOLDER envs
  HEADERS movingai.hpp map_generator.hpp
  SOURCES movingai.cpp map_generator.cpp
  DEPS mrmp::core)

mrmp_add_library(envs
  SOURCES robot_body.cpp workspace.cpp mesh_workspace.cpp
          fcl_geometric_model.cpp lattice_conflict_checker.cpp roadmap_conflict_checker.cpp
          roadmap_conflict_places.cpp roadmap_conflict_pairs.cpp roadmap_conflict_tables.cpp
          problem_spec.cpp problem_file.cpp problem.cpp problem_setting.cpp problem_robots.cpp
          problem_generator.cpp
          plan_io.cpp plan_formats.cpp
  DEPS mrmp::core mrmp::movingai mrmp::geometry mrmp::robots mrmp::roadmaps
  PRIVATE_DEPS nlohmann_json::nlohmann_json yaml-cpp)
