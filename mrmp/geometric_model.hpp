#pragma once
/// \file
/// Exact geometry of a team of robots, for independent checks of plans.

#include <cstdint>

#include "mrmp/ids.hpp"

namespace mrmp {

/// How motions over one timestep are checked for collisions.
enum class EdgeCheck : std::uint8_t {
  Midpoint,  ///< robots at the midpoints of their motions (the founding study's scheme)
  Swept,     ///< the motions checked continuously and conservatively
};

/// Collision queries on robot configurations, answered from the robots' geometry (not from any
/// precomputed table). Configurations are the agents' roadmap configurations.
///
/// Conventions: touching an obstacle is a collision; two robots that only touch do not collide.
/// Implementations document their tolerances.
class GeometricModel {
 public:
  virtual ~GeometricModel() = default;

  /// Whether agent a at configuration c is clear of every static obstacle.
  virtual bool isFree(AgentId a, const double* c) const = 0;
  /// Whether agent a moving from c0 to c1 (interpolated in its space) stays clear of obstacles
  /// at every instant (continuous, conservative).
  virtual bool isMotionFree(AgentId a, const double* c0, const double* c1) const = 0;
  /// Whether agents a at ca and b at cb overlap.
  virtual bool overlap(AgentId a, const double* ca, AgentId b, const double* cb) const = 0;
  /// Whether a moving ca0->ca1 and b moving cb0->cb1 over the same interval overlap at any
  /// common instant (continuous, conservative).
  virtual bool motionsOverlap(AgentId a, const double* ca0, const double* ca1, AgentId b,
                              const double* cb0, const double* cb1) const = 0;
  /// Radius of a disc centred at (c[0], c[1]) that contains agent a at any configuration c
  /// (used to skip pairs that are far apart).
  virtual double boundingRadius(AgentId a) const = 0;
};

}  // namespace mrmp
