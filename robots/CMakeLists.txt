mrmp_add_library(robots
  SOURCES urdf_robot.cpp
  DEPS mrmp::core mrmp::geometry
  PRIVATE_DEPS urdfdom::urdfdom_model)
