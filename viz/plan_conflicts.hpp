#pragma once
/// \file
/// Every conflict of a plan, for drawing.

#include <cstddef>
#include <vector>

#include "mrmp/geometric_model.hpp"
#include "mrmp/instance.hpp"
#include "mrmp/path.hpp"
#include "mrmp/viz/scene.hpp"

namespace mrmp::viz {

/// The conflicts of a plan, merged into episodes.
struct ConflictList {
  std::vector<ConflictEpisode> episodes;  ///< sorted by t0, then agents
  bool truncated = false;                 ///< stopped at the limit: there are more
};

/// Every pair of agents of `solution` that collide, at which times and where, decided from the
/// robots' geometry as validateSolution decides it (mrmp/validate.hpp): footprints overlapping
/// at an integer time, or during a unit interval (at the motions' midpoints, or swept, as
/// `edge_check` says); agents stay at their last vertex after their path ends. Where
/// validateSolution stops at the first violation, this lists them all: collisions of one pair
/// at consecutive times (a time t, the interval after it, time t + 1...) form one episode.
/// Stops after `max_episodes` episodes. Positions are mapped into `frame`. The paths must be
/// well formed on their agents' roadmaps (std::invalid_argument otherwise, from expandPath).
ConflictList listConflicts(const Instance& instance, const Solution& solution,
                           const GeometricModel& geometry, EdgeCheck edge_check, const Frame& frame,
                           std::size_t max_episodes = 10000);

}  // namespace mrmp::viz
