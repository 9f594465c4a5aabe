#pragma once
/// \file
/// Conflict-Based Search with motion constraints.
///
/// Sharon, Stern, Felner, Sturtevant, "Conflict-based search for optimal multi-agent
/// pathfinding", Artificial Intelligence 219, 2015 - the vanilla algorithm as analysed by Lee,
/// Motes, Morales, Amato, "An Analysis of Constraint-Based Multi-Agent Pathfinding Algorithms".
///
/// Best-first search over the constraint tree by sum of costs. A node's conflict is the first
/// one in time (vertex conflicts at t before motion conflicts over [t, t+1], then by agent ids);
/// it makes two children, each forbidding one agent its own place at that time: its vertex at
/// t, or the edge (a wait counting as the edge (v, v)) it is traversing, at the time it started
/// it. At resolution >= 2 the two agents may be on different vertices.
///
/// Tie-breaking, as in Sharon et al.: between constraint-tree nodes of equal cost, fewer
/// conflicting pairs of agents first, then the most recently generated node; in the low level,
/// between paths of equal cost, fewer conflicts with the other agents' current paths (a conflict
/// avoidance table counting conflicts of the conflict model, so at r >= 2 also neighbouring
/// places; the root's paths avoid the agents planned before them). Both only order equally good
/// choices, so they never change the cost; each can be switched off ("hl_conflict_ties",
/// "ll_cat").
///
/// Guarantees: optimal (minimum sum of costs) under the conflict model, and complete for
/// solvable instances given enough time (with "ll_max_expansions" = 0).
///
/// Status: `solved`; `infeasible` when a goal is unreachable from its start, or when the
/// constraint tree runs out of nodes (a proof that no solution exists under the conflict model;
/// instances without a solution usually run into the time or node limit instead, as the tree
/// is infinite); `exhausted` instead of `infeasible` when a low-level search was cut by
/// "ll_max_expansions" (the tree was not searched completely); `timeout`, `node_limit`,
/// `interrupted` from the Termination.

#include "mrmp/solvers/solver.hpp"
#include "mrmp/solvers/space_time_astar.hpp"

namespace mrmp {

/// CBS (registry name "cbs").
class CbsSolver : public Solver {
 public:
  /// Parameters of CBS.
  struct Params {
    LowLevelParams low_level;     ///< "ll_max_expansions"
    bool conflict_ties = true;    ///< "hl_conflict_ties": equal-cost nodes by conflicting pairs
    bool avoidance_table = true;  ///< "ll_cat": low-level ties by conflicts with other paths

    /// Reads key/value pairs; throws InputError for an unknown key or a bad value.
    static Params fromList(const ParamList& list);
    /// The parameters as key/value pairs.
    ParamList toList() const;
  };

  CbsSolver() = default;
  explicit CbsSolver(const Params& params) : params_(params) {}

  std::string name() const override { return "cbs"; }
  ParamList params() const override { return params_.toList(); }
  SolveResult solve(const SolveInput& input) override;

 private:
  Params params_;
};

}  // namespace mrmp
