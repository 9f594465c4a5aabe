#pragma once
/// \file
/// Types shared by the sampling-based and lattice roadmap builders: sampling bounds, validity
/// predicates (the caller wires them to a collision checker) and the edge timing rule.

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include "mrmp/error.hpp"
#include "mrmp/ids.hpp"
#include "mrmp/roadmap.hpp"

namespace mrmp {

/// Axis-aligned sampling bounds of the (x, y) part of a configuration. For SE2 the yaw always
/// ranges over [-pi, pi).
struct ConfigBounds {
  double min_x;  ///< smallest x
  double max_x;  ///< largest x
  double min_y;  ///< smallest y
  double max_y;  ///< largest y
};

/// Whether a configuration (2 doubles for R2, 3 for SE2: x, y, yaw) is collision-free.
using StateValidity = std::function<bool(const double* config)>;

/// Whether the whole straight motion from `from` to `to` is collision-free: linear in x, y and,
/// for SE2, along the shorter arc in yaw (as Roadmap::interpolate). Builders call it only for
/// valid endpoints and in one direction per edge, so it should be symmetric.
using MotionValidity = std::function<bool(const double* from, const double* to)>;

/// How fast a robot moves along roadmap edges.
struct EdgeTiming {
  double speed = 1.0;          ///< distance units per timestep (> 0)
  double angular_speed = 1.0;  ///< radians per timestep (> 0; SE2 only)
};

/// Timesteps needed to traverse the straight motion from a to b:
/// max(1, ceil(max(translation / speed, |shortest yaw change| / angular_speed) - 1e-9)), the yaw
/// term only for SE2. Throws InputError for a non-positive or non-finite speed and when the
/// result exceeds 65535 (the longest duration a Roadmap stores).
inline Timestep edgeDuration(ConfigSpace space, const double* a, const double* b,
                             const EdgeTiming& timing) {
  if (!(timing.speed > 0.0) || !std::isfinite(timing.speed)) {
    throw InputError("edge timing: speed must be positive and finite, got " +
                     std::to_string(timing.speed));
  }
  double steps = std::hypot(b[0] - a[0], b[1] - a[1]) / timing.speed;
  if (space == ConfigSpace::SE2) {
    if (!(timing.angular_speed > 0.0) || !std::isfinite(timing.angular_speed)) {
      throw InputError("edge timing: angular speed must be positive and finite, got " +
                       std::to_string(timing.angular_speed));
    }
    constexpr double kTwoPi = 6.28318530717958647692;
    const double turn = std::abs(std::remainder(b[2] - a[2], kTwoPi));
    steps = std::max(steps, turn / timing.angular_speed);
  }
  const double rounded = std::ceil(steps - 1e-9);
  if (!(rounded <= 65535.0)) {
    throw InputError("edge timing: an edge needs " + std::to_string(rounded) +
                     " timesteps, more than the 65535 a roadmap edge can last");
  }
  return std::max<Timestep>(1, static_cast<Timestep>(rounded));
}

}  // namespace mrmp
