mrmp_add_test(core_roadmap_test SOURCES roadmap_test.cpp LIBS mrmp::core)
mrmp_add_test(core_validate_test SOURCES validate_test.cpp LIBS mrmp::core)
mrmp_add_test(core_trajectory_test SOURCES trajectory_test.cpp LIBS mrmp::core)
mrmp_add_test(core_svg_text_test SOURCES svg_text_test.cpp LIBS mrmp::core)
