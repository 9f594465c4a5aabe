#pragma once
/// \file
/// Rigid bodies made of shapes, and collision and distance queries between them.

#include <memory>
#include <vector>

#include "mrmp/geometry/pose2.hpp"
#include "mrmp/geometry/shape.hpp"

namespace mrmp {

namespace detail {
struct RigidBodyData;
}

/// A rigid body: a set of shapes fixed in one frame, prepared for collision queries.
///
/// `offset` grows (> 0) or shrinks (< 0) every primitive by that distance on every side (a box's
/// sides change by 2 * offset, a sphere's radius by offset). It is how tolerances are applied:
/// a body grown by a small epsilon makes touching count as collision, a body shrunk by it makes
/// touching not count. Meshes are used as they are (they cannot be offset exactly).
/// Queries are const and thread-safe.
class RigidBody {
 public:
  /// Prepares `shapes` (at least one). Throws std::invalid_argument for an empty list, a shape
  /// that checkShape rejects or a primitive that the offset would make empty.
  explicit RigidBody(std::vector<Shape> shapes, double offset = 0.0);
  ~RigidBody();
  RigidBody(RigidBody&&) noexcept;
  RigidBody& operator=(RigidBody&&) noexcept;
  RigidBody(const RigidBody&) = delete;
  RigidBody& operator=(const RigidBody&) = delete;

  /// The shapes as given (before the offset).
  const std::vector<Shape>& shapes() const noexcept;
  /// The offset applied to primitives.
  double offset() const noexcept;
  /// Largest planar distance from the body's z axis to any of its points (offset included).
  double planarRadius() const noexcept;

  /// Internal representation (FCL geometry), for the geometry module's own queries.
  const detail::RigidBodyData& data() const noexcept { return *data_; }

 private:
  std::unique_ptr<detail::RigidBodyData> data_;
};

/// Whether body a at pose pa and body b at pose pb intersect (touching counts as intersecting).
bool collide(const RigidBody& a, const Pose2& pa, const RigidBody& b, const Pose2& pb);

/// Distance between a at pa and b at pb; 0 when they intersect. Accurate to about 1e-9.
double distance(const RigidBody& a, const Pose2& pa, const RigidBody& b, const Pose2& pb);

}  // namespace mrmp
