mrmp_add_test(roadmaps_hybrid_grid_test SOURCES hybrid_grid_roadmap_test.cpp LIBS mrmp::envs)
mrmp_add_test(roadmaps_ompl_test SOURCES ompl_roadmaps_test.cpp LIBS mrmp::roadmaps)
mrmp_add_test(roadmaps_io_test SOURCES roadmap_io_test.cpp LIBS mrmp::roadmaps)
