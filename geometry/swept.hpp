#pragma once
/// \file
/// Continuous (swept) collision checks that cannot miss a collision.
///
/// FCL's own continuousCollide, with default settings, can step over thin bodies; these checks
/// instead bound how far any point of a body can move between two sampled instants and only
/// declare an interval free when the measured distance exceeds that bound. They are
/// conservative: an interval is reported colliding when freedom cannot be proven down to
/// `min_interval` of the motion.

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
