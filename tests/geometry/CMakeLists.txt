mrmp_add_test(geometry_mesh_loader_test SOURCES mesh_loader_test.cpp LIBS mrmp::geometry)
mrmp_add_test(geometry_collision_test SOURCES collision_test.cpp LIBS mrmp::geometry)
mrmp_add_test(geometry_swept_test SOURCES swept_test.cpp LIBS mrmp::geometry)
