#pragma once
/// \file
/// Search over priority orderings, shared by CBSw/P (best-first) and PBS (depth-first).

#include "mrmp/solvers/solver.hpp"
#include "mrmp/solvers/space_time_astar.hpp"

namespace mrmp::detail {

/// How the priority tree is explored.
enum class PriorityOrder : std::uint8_t {
  BestFirst,   ///< lowest sum of costs first (CBSw/P)
  DepthFirst,  ///< the cheaper child first, backtracking on failure (PBS)
};

/// Runs the priority search. A node holds a set of priority pairs and one path per agent. Its
/// first conflict between i and j makes two children, adding i before j or j before i; in a
/// child the lower agent is replanned, then, in topological order, every agent below it whose
/// path now conflicts with an agent above it, each avoiding the paths of all agents above it
/// (PBS's plan update). Children with a priority cycle or a failed replan are pruned.
/// With `avoidance_table`, the low level breaks ties between equally short paths by fewer
/// conflicts with the agents that are not above it (a conflict avoidance table of the conflict
/// model), the root's paths included (each avoids the agents planned before it).
SolveResult prioritySearch(const SolveInput& input, PriorityOrder order,
                           const LowLevelParams& low_level, bool avoidance_table);

}  // namespace mrmp::detail
