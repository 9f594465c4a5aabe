#pragma once
/// \file
/// CBS with priorities (CBSw/P): best-first search over priority trees.
///
/// Ma, Harabor, Stuckey, Li, Koenig, "Searching with consistent prioritization for multi-agent
/// path finding", AAAI 2019 (its best-first variant), as analysed by Lee, Motes, Morales, Amato,
/// "An Analysis of Constraint-Based Multi-Agent Pathfinding Algorithms", where it is called
/// CBSw/P and its constraints "aggressive": at a conflict between i and j one child makes i
/// precede j, the other j precede i, and the lower agent replans to avoid the higher agent's
/// whole path (vertices, motions and its goal after arrival).
///
/// Guarantees: every returned solution is conflict-free; its cost is never below the optimum
/// (it is not optimal in general) and the search is incomplete (some solvable instances have no
/// solution consistent with any total priority order).
///
/// Low level: "low_level" = astar (default: the study's trees) or sipp (solvers/sipp.hpp: the
/// same path costs, with far fewer expansions where an agent must wait for a higher one).
///
/// Status: `solved`; `infeasible` only when a goal is unreachable from its start (a proof);
/// `exhausted` when every priority order the tree can reach fails (a solution may still exist:
/// incomplete); `timeout`, `node_limit`, `interrupted` from the Termination.

#include "mrmp/solvers/solver.hpp"
#include "mrmp/solvers/space_time_astar.hpp"

namespace mrmp {

/// CBSw/P (registry name "cbswp").
class CbswpSolver : public Solver {
 public:
  /// Parameters of CBSw/P.
  struct Params {
    LowLevelParams low_level;     ///< "ll_max_expansions", "low_level" (astar | sipp)
    bool avoidance_table = true;  ///< "ll_cat": low-level ties by conflicts with lower agents
    static Params fromList(const ParamList& list);
    ParamList toList() const;
  };

  CbswpSolver() = default;
  explicit CbswpSolver(const Params& params) : params_(params) {}
  std::string name() const override { return "cbswp"; }
  ParamList params() const override { return params_.toList(); }
  SolveResult solve(const SolveInput& input) override;

 private:
  Params params_;
};

}  // namespace mrmp
