#pragma once
/// \file
/// Static obstacles in a broadphase structure.

#include <cstddef>
#include <memory>

#include "mrmp/geometry/pose2.hpp"
#include "mrmp/geometry/rigid_body.hpp"
#include "mrmp/geometry/shape.hpp"

namespace mrmp {

namespace detail {
struct ObstacleSetData;
}

/// A set of static obstacles (shapes at world poses) in an FCL dynamic AABB tree.
/// Add every obstacle, then query; queries are const and thread-safe.
class ObstacleSet {
 public:
  ObstacleSet();
  ~ObstacleSet();
  ObstacleSet(ObstacleSet&&) noexcept;
  ObstacleSet& operator=(ObstacleSet&&) noexcept;

  /// Adds `shape` (its origin is composed with `pose`) as an obstacle. Throws
  /// std::invalid_argument when checkShape(shape, pose) rejects it, so that no obstacle is
  /// silently left out of the queries.
  void add(const Shape& shape, const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity());
  /// Number of obstacles.
  std::size_t size() const noexcept;

  /// Whether `body` at `pose` intersects any obstacle (touching counts).
  bool collides(const RigidBody& body, const Pose2& pose) const;
  /// Distance from `body` at `pose` to the nearest obstacle (0 when colliding, +inf when the set
  /// is empty). Accurate to about 1e-9.
  double distance(const RigidBody& body, const Pose2& pose) const;

 private:
  std::unique_ptr<detail::ObstacleSetData> data_;
};

}  // namespace mrmp
