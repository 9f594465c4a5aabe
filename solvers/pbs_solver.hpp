#pragma once
/// \file
/// Priority-Based Search (PBS): depth-first search over priority trees.
///
/// Ma, Harabor, Stuckey, Li, Koenig, "Searching with consistent prioritization for multi-agent
/// path finding", AAAI 2019. The same node expansion as CBSw/P (PBS's plan update), explored
/// depth first; which conflict is split and which children are made: "conflict", "siblings".
///
/// Guarantees: returned solutions are conflict-free; neither optimal nor complete.
///
/// Low level: "low_level" = auto (default), astar or sipp; all give paths of the same optimal
/// cost, ties between equal-cost paths are broken differently. auto runs space-time A* on
/// lattices of spacing >= 1 (MovingAI grids at r = 1) and SIPP (solvers/sipp.hpp) on every other
/// roadmap, as measured (benchmarks/micro.cpp, BM_PrioritySolverLowLevel: whole solves, CPU
/// time, random 32 x 32 map, 10 % obstacles, 32 / 20 / 12 agents: SIPP at r = 1 1.24x slower,
/// r = 2 1.21x faster, r = 4 3.9x faster than A*). At r = 1 benchmarks/peer_table (one run each
/// at different loads, conflict = earliest, siblings = eager) had PBS with SIPP solve fewer agents
/// on random-32-32-10, den312d and empty-32-32 (medians 270 / 210 / 220 against 305 / 230 / 350)
/// and about as many on room and maze (94 / 60 against 92 / 54).
///
/// Conflict choice: "conflict" = newest (default) or earliest (PriorityConflict). newest splits a
/// node on a conflict of the agent planned last along the branch, as the public PBS
/// (Jiaoyang-Li/PBS) does, so the depth-first search keeps resolving the conflicts its last
/// replan made; earliest (CBSw/P's rule, PBS's default before) takes the node's first conflict in
/// time, which jumps between unrelated parts of the plan. benchmarks/peer_table, r = 1, scenario
/// 1, 10 s of CPU per instance, eager siblings: earliest solved k = 84 on room-32-32-4 and 52 on
/// maze-32-32-2, newest 120 and 80.
///
/// Children: "siblings" = lazy (default), eager or cost (PrioritySiblings). eager generates both
/// children and explores the cheaper first (the paper's and the public PBS's rule); lazy
/// generates only the child that keeps the conflict's recently planned agent above the other
/// (newest; with earliest the one that replans the conflict's first agent) and its sibling only
/// if the search backtracks to it; cost is lazy while that child costs no more than its parent,
/// else eager (eager's choices; it saved only 0.9x the CPU time on maze-32-32-2 scenario 1).
/// benchmarks/peer_table, r = 1, 30 s of CPU per instance, conflict = newest, largest k solved
/// (scenario 1 / 2): lazy room-32-32-4 120 / 140, maze-32-32-2 92 / 60, random-32-32-10 350 / -,
/// empty-32-32 450 / -, den312d 240 / 300; eager 120 / -, 80 / 84, 300 / -, 350 / -. On the
/// instances both solved lazy spent 0.08 (random) to 0.25 (maze) of eager's CPU time and about half
/// its nodes, for sums of costs 4-8 % higher. lazy is the default for the maps it wins; on
/// maze-32-32-2 scenario 2 it dives without ever backtracking (k = 64: 1436 nodes, none pruned, in
/// 30 s) where eager solves 84, and neither reaches the public PBS's 88 there (its median over the
/// two scenarios: lazy 76, eager 82); lazy with the eager restart below does (92). (These figures
/// are without restarts.)
///
/// Restart: "restart" = 4 (default) or any count of expansions per agent, 0 for never. With lazy
/// or cost siblings, a search that has expanded restart x (number of agents) nodes without a
/// solution starts over from the root with eager siblings (the tree is dropped, the statistics
/// keep counting). Lazy dives that succeed are short (mrmp solve, at the frontier of the five maps
/// of issue 13: 1.3 to 2.6 expansions per agent, e.g. maze-32-32-2 scenario 1 with 92 agents 210
/// nodes, random-32-32-10 scenario 2 with 400 agents 631), while the ones that fail run on for
/// thousands of nodes (maze-32-32-2 scenario 2 with 64 agents: 2,393 in 30 s), where eager
/// solves. benchmarks/peer_table, r = 1, scenarios 1-2, 30 s of CPU, one run: with restart = 4
/// the medians were random-32-32-10 375, room-32-32-4 130, maze-32-32-2 92, den312d 295,
/// empty-32-32 475+ (lazy without restarts, an earlier run: 375 / 130 / 76 / 250 / 475+; the
/// public PBS in issue 13: 280 / 120 / 88 / 220 / 300); restart = 2 and restart = 8 gave the same
/// medians as 4 on maze-32-32-2, room-32-32-4 and den312d (another run, the same settings).
///
/// Status: `solved`; `infeasible` only when a goal is unreachable from its start (a proof);
/// `exhausted` when the depth-first search has backtracked out of every branch (a solution may
/// still exist: incomplete); `timeout`, `node_limit`, `interrupted` from the Termination.

#include "mrmp/solvers/priority_search.hpp"
#include "mrmp/solvers/solver.hpp"
#include "mrmp/solvers/space_time_astar.hpp"

namespace mrmp {

/// PBS (registry name "pbs").
class PbsSolver : public Solver {
 public:
  /// Parameters of PBS.
  struct Params {
    LowLevelParams low_level{0, LowLevelKind::Auto};  ///< "ll_max_expansions", "low_level"
    bool avoidance_table = true;  ///< "ll_cat": low-level ties by conflicts with lower agents
    /// "conflict": earliest | newest, the conflict a node is split on (PriorityConflict).
    PriorityConflict conflict = PriorityConflict::Newest;
    /// "siblings": eager | lazy | cost, which children an expansion makes (PrioritySiblings).
    PrioritySiblings siblings = PrioritySiblings::Lazy;
    /// "restart": with lazy or cost siblings, expansions per agent before the search starts
    /// over with eager siblings (0: never; see the file comment).
    std::uint32_t restart_per_agent = 4;
    static Params fromList(const ParamList& list);
    ParamList toList() const;
  };

  PbsSolver() = default;
  explicit PbsSolver(const Params& params) : params_(params) {}
  std::string name() const override { return "pbs"; }
  ParamList params() const override { return params_.toList(); }
  SolveResult solve(const SolveInput& input) override;

 private:
  Params params_;
};

}  // namespace mrmp
