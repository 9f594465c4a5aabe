mrmp_add_library(roadmaps
  SOURCES hybrid_grid_roadmap.cpp prm_roadmap.cpp ompl_lattice_roadmap.cpp roadmap_io.cpp
          roadmap_io_graphml.cpp
  DEPS mrmp::core
  PRIVATE_DEPS mrmp_ompl)
