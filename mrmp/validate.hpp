#pragma once
/// \file
/// Independent plan validation.

#include <string>

#include "mrmp/geometric_model.hpp"
#include "mrmp/instance.hpp"
#include "mrmp/path.hpp"

namespace mrmp {

/// What validateSolution checks.
struct ValidationOptions {
  EdgeCheck edge_check = EdgeCheck::Midpoint;  ///< how robot-robot motions are checked
  bool check_obstacles = true;                 ///< also check clearance from static obstacles
};

/// The verdict of validateSolution: valid, or the first violation found.
struct ValidationResult {
  bool valid = true;
  std::string violation;  ///< one line naming the agent(s) and time; empty when valid
};

/// Checks `solution` against `instance` from the robots' geometry alone (no solver or
/// conflict-checker table is consulted): one path per agent, starting at its start at time 0 and
/// ending at its goal; every move a wait of one timestep or a roadmap edge of its duration;
/// every state and motion clear of obstacles; no two agents overlapping at any integer time nor
/// during any unit interval (at the motions' midpoints, or swept). Agents stay at their goals
/// after arriving.
ValidationResult validateSolution(const Instance& instance, const Solution& solution,
                                  const GeometricModel& geometry,
                                  const ValidationOptions& options = {});

}  // namespace mrmp
