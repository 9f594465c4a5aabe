mrmp_add_library(roadmaps
  SOURCES hybrid_grid_roadmap.cpp
  DEPS mrmp::core)
