#pragma once
/// \file
/// Plans as JSON files.

#include <string>

#include "mrmp/instance.hpp"
#include "mrmp/path.hpp"

namespace mrmp {

/// Writes `solution` as JSON: {"agents": [{"id", "start", "goal", "cost", "steps": [{"t", "v",
/// "x", "y"[, "yaw"]}, ...]}, ...]} with one step per timestep from 0 to the agent's arrival;
/// "v" is the vertex id, or -1 while inside a multi-timestep edge. Throws InputError when the
/// file cannot be written.
void savePlan(const Instance& instance, const Solution& solution, const std::string& path);

/// Reads a plan written by savePlan (only "t" and "v" are used: steps with v = -1 are skipped).
/// Throws ParseError naming the file for malformed JSON or missing fields, and for a plan whose
/// agent count differs from `instance`.
Solution loadPlan(const Instance& instance, const std::string& path);

}  // namespace mrmp
