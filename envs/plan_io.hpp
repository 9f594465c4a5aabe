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
/// Throws ParseError naming the file, and the agent and step index where there is one, for
/// malformed JSON; an agent count other than `instance`'s; an agent without steps or whose "id"
/// is not its position; a step without "t" or "v"; a time or vertex that is not a JSON integer
/// (3.5, 3.0 and "3" are not); a negative time, a first time other than 0 or times that do not
/// increase; a vertex id outside agent's roadmap (no truncation: 2^32 + 1 is not vertex 1); and
/// -1 (inside an edge) as the first or last step.
Solution loadPlan(const Instance& instance, const std::string& path);

}  // namespace mrmp
