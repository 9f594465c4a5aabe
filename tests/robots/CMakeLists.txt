mrmp_add_test(robots_urdf_robot_test SOURCES urdf_robot_test.cpp
  LIBS mrmp::robots console_bridge::console_bridge)
