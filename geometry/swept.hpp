#pragma once
/// \file
/// Continuous (swept) collision checks that cannot miss a collision.
///
/// FCL's own continuousCollide, with default settings, can step over thin bodies; these checks
/// use conservative advancement instead: from a collision-free instant they move forward only as
/// far as the measured distance proves free, given an upper bound on how fast the gap can close
/// (for convex parts: the approach speed along the separating direction plus the rotational
/// speeds; otherwise the full relative speed). They cannot miss a collision. They are
/// conservative: a motion is reported colliding when freedom cannot be proven with steps of at
/// least `min_interval` of the motion, or within a bounded number of steps.

#include <vector>

#include "mrmp/geometry/obstacle_set.hpp"
#include "mrmp/geometry/pose2.hpp"
#include "mrmp/geometry/rigid_body.hpp"

namespace mrmp {

/// Resolution limit of the swept checks, as a fraction of the motion's duration.
inline constexpr double kSweptMinInterval = 1e-7;

/// Upper bound on how far any point of `body` moves while its pose goes linearly from p0 to p1.
double sweepLength(const RigidBody& body, const Pose2& p0, const Pose2& p1);

/// Whether a, moving from pa0 to pa1, and b, moving from pb0 to pb1, over the same time
/// interval (both with constant speed in x, y and yaw), intersect at a common instant.
bool sweptCollide(const RigidBody& a, const Pose2& pa0, const Pose2& pa1, const RigidBody& b,
                  const Pose2& pb0, const Pose2& pb1, double min_interval = kSweptMinInterval);

/// A planar outline of a rigid body, for quick proofs that two bodies stay apart: per shape of
/// the body, a convex polygon grown by a radius that contains the shape's projection onto the xy
/// plane (in the body frame; primitives as grown by a positive offset, unshrunk by a negative
/// one). Two bodies whose outlines are apart are apart in space; the converse does not hold (the
/// outlines ignore heights, and meshes count as solid).
class PlanarOutline {
 public:
  /// One convex piece: the corners of a polygon (counter-clockwise; one corner for a point, two
  /// for a segment), grown by `radius`.
  struct Piece {
    std::vector<Eigen::Vector2d> corners;
    double radius = 0.0;
    double reach = 0.0;  ///< largest distance of a point of the piece from the body's z axis
  };

  /// The outline of `body`, one piece per shape.
  explicit PlanarOutline(const RigidBody& body);

  /// The pieces, in the order of the body's shapes.
  const std::vector<Piece>& pieces() const noexcept { return pieces_; }

 private:
  std::vector<Piece> pieces_;
};

/// A quick exclusion test for collide(): true when the outlines of a at pa and b at pb are so far
/// apart that collide(a, pa, b, pb) is certainly false. `oa` and `ob` are the outlines of a and b.
bool surelyApart(const PlanarOutline& oa, const Pose2& pa, const PlanarOutline& ob,
                 const Pose2& pb);

/// A quick exclusion test for sweptCollide(): true when the outlines stay so far apart during the
/// motions that sweptCollide(a, pa0, pa1, b, pb0, pb1, min_interval) is certainly false (apart
/// by more than FCL's accuracy and by enough for its advancement to finish within its step
/// budget). Planar conservative advancement on the outlines: much cheaper than the FCL queries.
/// False says nothing. `oa` and `ob` are the outlines of a and b.
bool sweptSurelyApart(const RigidBody& a, const PlanarOutline& oa, const Pose2& pa0,
                      const Pose2& pa1, const RigidBody& b, const PlanarOutline& ob,
                      const Pose2& pb0, const Pose2& pb1, double min_interval = kSweptMinInterval);

/// sweptCollide(a, pa0, pa1, b, pb0, pb1, min_interval), the same answer faster with the outlines
/// `oa` of a and `ob` of b: FCL at the first instants only where the outlines meet (nearest
/// first), then sweptSurelyApart, then FCL at the instant of closest approach and on finer grids
/// (a colliding instant is one the advancement cannot step over), and FCL's advancement last.
bool sweptCollide(const RigidBody& a, const PlanarOutline& oa, const Pose2& pa0, const Pose2& pa1,
                  const RigidBody& b, const PlanarOutline& ob, const Pose2& pb0, const Pose2& pb1,
                  double min_interval = kSweptMinInterval);

/// Whether `body` moving from p0 to p1 touches any obstacle of `obstacles` at any instant.
bool sweptCollide(const ObstacleSet& obstacles, const RigidBody& body, const Pose2& p0,
                  const Pose2& p1, double min_interval = kSweptMinInterval);

}  // namespace mrmp
