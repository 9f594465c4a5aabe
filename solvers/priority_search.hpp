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

/// Which children of a priority-tree node are generated when it is expanded, depth first
/// (PbsSolver::Params::siblings). The preferred child is the one explored first on equal costs:
/// for PriorityConflict::Newest the one keeping the recently planned agent above, else the one
/// replanning the conflict's first agent.
enum class PrioritySiblings : std::uint8_t {
  Eager,  ///< both children; the cheaper is explored first
  Lazy,   ///< the preferred child alone; its sibling only when the search backtracks to it
  /// The preferred child alone while it costs no more than its parent (then Eager would explore
  /// it first too, but for a cheaper sibling), else both as Eager: Eager's choices, fewer
  /// children made.
  Cost,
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
  PrioritySiblings siblings = PrioritySiblings::Eager;  ///< depth first only
  /// Depth first with lazy or cost siblings: after this many expansions per agent without a
  /// solution, start over from the root with eager siblings (0: never).
  std::uint32_t restart_per_agent = 0;
};

/// Runs the priority search. A node holds a set of priority pairs and one path per agent. Its
/// first conflict between i and j makes two children, adding i before j or j before i; in a
/// child the lower agent is replanned, then, in topological order, every agent below it whose
/// path now conflicts with an agent above it, each avoiding the paths of all agents above it
/// (PBS's plan update). Children with a priority cycle or a failed replan are pruned.
/// With `avoidance_table`, the low level breaks ties between equally short paths by fewer
/// conflicts with the agents that are not above it (a conflict avoidance table of the conflict
/// model), the root's paths included (each avoids the agents planned before it).
/// `options.conflict` picks the conflict a node is split on; `options.restart_per_agent` bounds
/// a lazy dive before the search starts over with eager siblings.
SolveResult prioritySearch(const SolveInput& input, const PriorityOptions& options);

}  // namespace mrmp::detail
