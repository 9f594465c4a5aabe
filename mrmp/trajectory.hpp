#pragma once
/// \file
/// Agents' configurations sampled at the times a plan is checked at: every integer time, the
/// middle of every unit interval and its end. The validator (mrmp/validate.hpp) and the conflict
/// listing of the pictures (mrmp/viz/plan_conflicts.hpp) sample plans this way, so that both
/// judge the same configurations.

#include <cstddef>
#include <vector>

#include "mrmp/ids.hpp"
#include "mrmp/instance.hpp"
#include "mrmp/path.hpp"

namespace mrmp {

/// One agent's configurations at times 0..horizon, `dim` doubles each.
struct Trajectory {
  int dim = 2;               ///< doubles per configuration (Roadmap::dimension())
  std::vector<double> at;    ///< (horizon + 1) * dim: the state at time t
  std::vector<double> mid;   ///< (horizon + 1) * dim: the configuration at t + 1/2
  std::vector<double> next;  ///< (horizon + 1) * dim: the configuration at (t + 1)^- along the
                             ///< motion that starts at t

  /// The state at integer time t.
  const double* state(Timestep t) const { return &at[std::size_t(t) * dim]; }
  /// The configuration half way through the motion over [t, t + 1].
  const double* middle(Timestep t) const { return &mid[std::size_t(t) * dim]; }
  /// The configuration at the end of the motion over [t, t + 1] (where that motion leads).
  const double* end(Timestep t) const { return &next[std::size_t(t) * dim]; }
};

/// The trajectories of agents 0..n-1 of `solution` on their roadmaps of `instance`, n the
/// smaller of the two sizes, at times 0..horizon; an agent stays at its last vertex after its
/// path ends. Throws std::invalid_argument (from expandPath) when a move of a path is neither a
/// wait nor an edge of the right duration.
std::vector<Trajectory> sampleTrajectories(const Instance& instance, const Solution& solution,
                                           Timestep horizon);

}  // namespace mrmp
