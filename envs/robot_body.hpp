#pragma once
/// \file
/// A robot type's collision geometry, prepared for the conflict model's two kinds of test.

#include <memory>
#include <string>
#include <vector>

#include "mrmp/geometry/pose2.hpp"
#include "mrmp/geometry/rigid_body.hpp"
#include "mrmp/geometry/shape.hpp"
#include "mrmp/roadmap.hpp"

namespace mrmp {

/// Tolerances of the geometric model, in workspace units (cells for MovingAI maps).
///
/// FCL reports touching shapes as colliding. The model wants the opposite for two robots and
/// exactly that for a robot and an obstacle, robustly under rounding, so:
/// - obstacle tests use the robot's primitives grown by `obstacle` (touching an obstacle, or
///   coming closer than `obstacle`, is a collision);
/// - robot-robot tests use both robots' primitives shrunk by `robot` (robots that touch, or
///   overlap by less than 2 * `robot`, do not conflict).
/// Meshes are not offset, so for them touching counts as a collision in both tests.
struct CollisionTolerances {
  double obstacle = 1e-6;
  double robot = 1e-6;
};

/// A robot type: its shapes (in the base frame), how its configurations map to planar poses,
/// and the two offset bodies of CollisionTolerances.
class RobotBody {
 public:
  /// Builds the bodies. `space` is the configuration space of the robot's roadmaps:
  /// R2 configurations (x, y) keep yaw 0; SE2 configurations are (x, y, yaw).
  RobotBody(std::string name, std::vector<Shape> shapes, ConfigSpace space,
            const CollisionTolerances& tolerances = {});

  /// Name of the robot type.
  const std::string& name() const noexcept { return name_; }
  /// Configuration space of its roadmaps.
  ConfigSpace space() const noexcept { return space_; }
  /// The tolerances the bodies were built with.
  const CollisionTolerances& tolerances() const noexcept { return tolerances_; }
  /// The shapes as given.
  const std::vector<Shape>& shapes() const noexcept { return for_obstacles_.shapes(); }
  /// The body for obstacle tests (grown by tolerances().obstacle).
  const RigidBody& obstacleBody() const noexcept { return for_obstacles_; }
  /// The body for robot-robot tests (shrunk by tolerances().robot).
  const RigidBody& robotBody() const noexcept { return for_robots_; }
  /// Planar radius of the robot (unshrunk), for broadphase bounds.
  double radius() const noexcept { return for_obstacles_.planarRadius(); }
  /// The planar pose of configuration c.
  Pose2 pose(const double* c) const noexcept {
    return Pose2{c[0], c[1], space_ == ConfigSpace::SE2 ? c[2] : 0.0};
  }

  /// The study's robot: an axis-aligned square of side `side` (cells), height 1, no rotation.
  static RobotBody square(double side = 0.5, const CollisionTolerances& tolerances = {});

 private:
  std::string name_;
  ConfigSpace space_;
  CollisionTolerances tolerances_;
  RigidBody for_obstacles_;
  RigidBody for_robots_;
};

}  // namespace mrmp
