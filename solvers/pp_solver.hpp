#pragma once
/// \file
/// Prioritized planning.
///
/// Erdmann, Lozano-Perez, "On multiple moving objects", Algorithmica 2, 1987; Silver,
/// "Cooperative pathfinding", AIIDE 2005. Agents plan one after another in a fixed order, each
/// avoiding the paths of all earlier agents (through the conflict model, goals included). With
/// restarts, a failed order is replaced by a random permutation drawn from a seeded generator.
///
/// Guarantees: returned solutions are conflict-free; neither optimal nor complete.
///
/// Low level: "low_level" = auto (default), astar or sipp; all give paths of the same optimal
/// cost, ties between equal-cost paths are broken differently. auto runs space-time A* on
/// lattices of spacing >= 1 (MovingAI grids at r = 1) and SIPP (solvers/sipp.hpp) on every other
/// roadmap, as measured (benchmarks/micro.cpp, BM_PrioritySolverLowLevel: whole solves, CPU
/// time, random 32 x 32 map, 10 % obstacles, 32 / 20 / 12 agents: SIPP at r = 1 1.15x slower,
/// r = 2 1.33x faster, r = 4 1.9x faster than A*). At r = 1 benchmarks/peer_table (one run each
/// at different loads) had PBS with SIPP solve fewer agents on random-32-32-10, den312d and
/// empty-32-32 (medians 270 / 210 / 220 against 305 / 230 / 350) and about as many on room and
/// maze (94 / 60 against 92 / 54).
///
/// Status: `solved`; `infeasible` only when a goal is unreachable from its start (a proof);
/// `exhausted` when the first order and every restart failed (a solution may still exist:
/// incomplete); `timeout`, `interrupted` from the Termination.

#include <cstdint>

#include "mrmp/solvers/solver.hpp"
#include "mrmp/solvers/space_time_astar.hpp"

namespace mrmp {

/// Prioritized planning (registry name "pp").
class PpSolver : public Solver {
 public:
  /// Parameters of prioritized planning.
  struct Params {
    LowLevelParams low_level{0, LowLevelKind::Auto};  ///< "ll_max_expansions", "low_level"
    std::uint64_t restarts = 0;  ///< "restarts": random orders tried after the first fails
    std::uint64_t seed = 1;      ///< "seed" of the order shuffles
    static Params fromList(const ParamList& list);
    ParamList toList() const;
  };

  PpSolver() = default;
  explicit PpSolver(const Params& params) : params_(params) {}
  std::string name() const override { return "pp"; }
  ParamList params() const override { return params_.toList(); }
  SolveResult solve(const SolveInput& input) override;

 private:
  Params params_;
};

}  // namespace mrmp
