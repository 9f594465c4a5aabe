#pragma once
// FCL representation of geometry; included by the geometry module's .cpp files only.

#include <memory>
#include <vector>

#include <fcl/fcl.h>

#include "mrmp/geometry/shape.hpp"

namespace mrmp::detail {

/// One FCL geometry with its pose in the body frame.
struct FclPart {
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  fcl::Transform3d origin;
};

/// The FCL form of a RigidBody.
struct RigidBodyData {
  std::vector<Shape> shapes;
  double offset = 0.0;
  double planar_radius = 0.0;
  std::vector<FclPart> parts;
};

/// FCL geometry of `shape` grown by `offset` (primitives only).
std::shared_ptr<fcl::CollisionGeometryd> makeFclGeometry(const Shape& shape, double offset);

/// Whether two FCL parts at world transforms ta and tb intersect.
bool partsCollide(const FclPart& a, const fcl::Transform3d& ta, const FclPart& b,
                  const fcl::Transform3d& tb);

/// Distance between two FCL parts at world transforms (0 when intersecting).
double partsDistance(const FclPart& a, const fcl::Transform3d& ta, const FclPart& b,
                     const fcl::Transform3d& tb);

}  // namespace mrmp::detail
