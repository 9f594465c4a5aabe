#pragma once
/// \file
/// Search over priority orderings, shared by CBSw/P (best-first) and PBS (depth-first).

#include "mrmp/solvers/solver.hpp"
#include "mrmp/solvers/space_time_astar.hpp"

namespace mrmp {

/// Which conflict of a priority-tree node is resolved (PbsSolver::Params::conflict).
enum class PriorityConflict : std::uint8_t {
  Earliest,  ///< the node's first conflict in time (ConflictChecker::firstConflict)
  /// The earliest conflict of the most recently (re)planned agent that has one, as the public
  /// PBS does: the search keeps working on the agent it has just moved. Depth first, of two
  /// children of equal cost the one that keeps that agent above the other is explored first.
  Newest,
};

}  // namespace mrmp

namespace mrmp::detail {

/// How the priority tree is explored.
enum class PriorityOrder : std::uint8_t {
  BestFirst,   ///< lowest sum of costs first (CBSw/P)
  DepthFirst,  ///< the cheaper child first, backtracking on failure (PBS)
};

/// How the priority search runs.
struct PriorityOptions {
  PriorityOrder order = PriorityOrder::BestFirst;
  LowLevelParams low_level;
  bool avoidance_table = true;  ///< low-level ties by conflicts with the agents not above
  PriorityConflict conflict = PriorityConflict::Earliest;
  /// Depth first only: generate the child explored first alone (for Newest the one keeping the
  /// recently planned agent above, else the one replanning the conflict's first agent), its
  /// sibling only when the search backtracks to it, instead of both children, cheaper first.
  bool lazy_siblings = false;
};

/// Runs the priority search. A node holds a set of priority pairs and one path per agent. Its
/// first conflict between i and j makes two children, adding i before j or j before i; in a
/// child the lower agent is replanned, then, in topological order, every agent below it whose
/// path now conflicts with an agent above it, each avoiding the paths of all agents above it
/// (PBS's plan update). Children with a priority cycle or a failed replan are pruned.
/// With `avoidance_table`, the low level breaks ties between equally short paths by fewer
/// conflicts with the agents that are not above it (a conflict avoidance table of the conflict
/// model), the root's paths included (each avoids the agents planned before it).
/// `options.conflict` picks the conflict a node is split on.
SolveResult prioritySearch(const SolveInput& input, const PriorityOptions& options);

}  // namespace mrmp::detail
