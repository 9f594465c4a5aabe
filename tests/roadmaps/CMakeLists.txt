mrmp_add_test(roadmaps_hybrid_grid_test SOURCES hybrid_grid_roadmap_test.cpp LIBS mrmp::envs)
