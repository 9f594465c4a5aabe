mrmp_add_library(geometry
  SOURCES shape.cpp rigid_body.cpp obstacle_set.cpp swept.cpp mesh_loader.cpp
  DEPS mrmp::core Eigen3::Eigen
  PRIVATE_DEPS fcl assimp::assimp)
