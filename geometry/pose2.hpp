#pragma once
/// \file
/// Planar poses of rigid bodies.

#include <cmath>

#include <Eigen/Geometry>

namespace mrmp {

/// A pose in the plane: translation (x, y) and rotation `yaw` (radians) about the z axis.
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;

  /// The 3D transform of this pose.
  Eigen::Isometry3d isometry() const {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translate(Eigen::Vector3d(x, y, 0.0));
    t.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
    return t;
  }
};

/// The pose at fraction s in [0, 1] from a to b: linear in x, y, along the shorter arc in yaw.
inline Pose2 interpolate(const Pose2& a, const Pose2& b, double s) {
  constexpr double kTwoPi = 6.28318530717958647692;
  const double dyaw = std::remainder(b.yaw - a.yaw, kTwoPi);
  return Pose2{a.x + s * (b.x - a.x), a.y + s * (b.y - a.y), a.yaw + s * dyaw};
}

/// Absolute yaw change along the shorter arc from a to b.
inline double yawChange(const Pose2& a, const Pose2& b) {
  constexpr double kTwoPi = 6.28318530717958647692;
  return std::abs(std::remainder(b.yaw - a.yaw, kTwoPi));
}

}  // namespace mrmp
