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

#include "geometry/obstacle_set.hpp"
#include "geometry/pose2.hpp"
#include "geometry/rigid_body.hpp"

namespace mrmp {

/// Resolution limit of the swept checks, as a fraction of the motion's duration.
inline constexpr double kSweptMinInterval = 1e-7;

/// Upper bound on how far any point of `body` moves while its pose goes linearly from p0 to p1.
double sweepLength(const RigidBody& body, const Pose2& p0, const Pose2& p1);

/// Whether a, moving from pa0 to pa1, and b, moving from pb0 to pb1, over the same time
/// interval (both with constant speed in x, y and yaw), intersect at a common instant.
bool sweptCollide(const RigidBody& a, const Pose2& pa0, const Pose2& pa1, const RigidBody& b,
                  const Pose2& pb0, const Pose2& pb1, double min_interval = kSweptMinInterval);

/// Whether `body` moving from p0 to p1 touches any obstacle of `obstacles` at any instant.
bool sweptCollide(const ObstacleSet& obstacles, const RigidBody& body, const Pose2& p0,
                  const Pose2& p1, double min_interval = kSweptMinInterval);

}  // namespace mrmp
