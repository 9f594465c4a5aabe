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
/// Improvements, each a parameter, all off by default (then the constraint trees are exactly
/// those of the vanilla algorithm):
/// - "prioritize_conflicts" (ICBS: Boyarski, Felner, Stern, Sharon, Tolpin, Betzalel, Shimony,
///   "ICBS: Improved Conflict-Based Search Algorithm for Multi-Agent Pathfinding", IJCAI 2015):
///   each agent's MDD of its optimal paths under its constraints (solvers/mdd.hpp) tells whether
///   a conflict is cardinal (both children cost more: for both agents the constrained place -
///   vertex, edge interior, wait or edge sub-step - is the only place of its MDD level),
///   semi-cardinal (one child) or neither; the node splits on a cardinal conflict first, then
///   semi-cardinal, then the first in time. Only the earliest conflict of each pair of agents is
///   known (what the conflict checker reports), so a pair's later cardinal conflict is not seen.
/// - "bypass" (ICBS): a child whose replanned path keeps the node's cost with fewer conflicting
///   pairs gives its path to the node instead of being added; the node then splits again.
/// - "heuristic" = none | cg | dg | wdg: f = g + h with an admissible h from the node's conflicts
///   (solvers/cbs_heuristic.hpp): cg, the minimum vertex cover of the cardinal-conflict graph
///   (Felner, Li, Boyarski, Ma, Cohen, Kumar, Koenig, "Adding Heuristics to Conflict-Based
///   Search for Multi-Agent Path Finding", ICAPS 2018); dg, that of the dependency graph, where
///   two agents depend when no pair of their MDDs' paths is conflict-free under the conflict
///   model (Li, Felner, Boyarski, Ma, Koenig, "Improved Heuristics for Multi-Agent Path Finding
///   with Conflict-Based Search", IJCAI 2019); wdg (the same paper), the minimum weighted vertex
///   cover of that graph, each dependent or cardinal pair weighing the least rise of its two
///   agents' sum of costs, from a two-agent CBS under both agents' constraints of the node
///   (cached per pair of constraint nodes; a lower bound when its node budget, "wdg_nodes",
///   runs out, 1 when a low-level search of it was cut; its low-level searches count in the stats'
///   ll_* figures and low_level_s, and, as all of the heuristic's work, in conflicts_s too, so the
///   two times overlap). Each unit of cover is one timestep: a cardinal or dependent pair makes at
///   least one of its agents arrive later. h is computed when a node is first taken from the open
///   list; a node whose f rises goes back (children start from their parent's f, which is
///   admissible as their solutions are a subset of the parent's).
/// - "target_reasoning" (Li, Harabor, Stuckey, Koenig, Ma, "Pairwise symmetry reasoning for
///   multi-agent path finding search", AIJ 2021), under our conflict model: a conflict at t (a
///   state at t, or motions over [t, t+1]) is a target conflict when one agent, b, is resting at
///   its goal then (its arrival time <= t; when both are, b is the one that arrived later, and
///   on equal arrivals the conflict's second agent). It splits into "b arrives after t" (a
///   length constraint: ConstraintTable::requireArrivalAfter, b may still pass or wait at its
///   goal at t) and "a is at no place conflicting with b resting at its goal, at any time >= t"
///   (every state, wait and edge sub-step of a's roadmap that the conflict checker says
///   conflicts with b at its goal, forbidden from t on, as restingReservations in
///   solvers/reservation.hpp gives them); every solution has one or the other. The first branch
///   always raises b's cost, and the second forbids a superset of a's ordinary constraint, so the
///   MDD classification (which sees b's side as cardinal, b being alone at its goal after its
///   arrival) and the heuristics stay admissible; the WDG's two-agent CBS keeps ordinary
///   splitting. (Sipp hands a table with a length constraint to space-time A*.)
///   With prioritize_conflicts, target conflicts go first among equally cardinal conflicts.
///   Alone, over vanilla CBS, it changed little: on 12 fixed instances (random-32-32-10,
///   room-32-32-4, maze-32-32-2, den312d at r = 1 and 2, 10 to 40 agents, 20 s) the same 10
///   solved, with 0.97 - 1.0 of vanilla's nodes.
///
/// - "corridor_reasoning" (Li, Gange, Harabor, Stuckey, Ma, Koenig, "New Techniques for Pairwise
///   Symmetry Breaking in Multi-Agent Path Finding", ICAPS 2020), generalised from grids to any
///   roadmap (solvers/corridor_reasoning.hpp): a corridor is a chain of degree-2 vertices between
///   two end vertices; where the conflict model makes every same-vertex and every swapping
///   configuration of the two agents' robot types in it a conflict and its edges take one
///   timestep, two agents crossing it in opposite directions cannot overlap in time. A conflict
///   with one place inside a corridor and the other inside it or at an end, neither agent
///   starting inside, splits into "a is not at its exit end at any time <= T_a" and the same for
///   b (range constraints, ConstraintKind::Range; T from the earliest times each agent can reach
///   each end under its constraints, through or around the corridor); every solution has one or
///   the other. It applies only when both current paths break their range constraint (so both
///   children differ from the node); otherwise the conflict splits as usual. Footprint conflicts
///   at r >= 2 keep it correct (any collision model that includes same-vertex and swap
///   conflicts does), and PRM chains qualify when their edges take one timestep. With
///   prioritize_conflicts, corridor conflicts go after target conflicts and before the others
///   among equally cardinal ones. Measured (mrmp solve -s cbsh, room-32-32-4 at r = 1, 20 s,
///   one run, load average 1-2 on 2 cores): scenario 2 with 28 agents and scenario 3 with 28 ran
///   out of time without it (43,906 and 44,398 nodes) and solved with it (3,407 nodes in 2.0 s,
///   5,470 in 2.4 s); scenario 1 with 32 agents: 442 nodes -> 217 before the preference; with it,
///   scenario 1 with 36 and scenario 2 with 32 solved where cbsh without corridors ran out of
///   time. On den312d, maze-32-32-2 and random-32-32-10 the node counts changed by -15 % to +14 %
///   on the instances at the frontier tried (den312d 56 agents, maze 28, random 72 - 92).
///
/// - "disjoint_splitting" (Li, Harabor, Stuckey, Felner, Ma, Koenig, "Disjoint Splitting for
///   Multi-Agent Path Finding with Conflict-Based Search", ICAPS 2019), under our conflict
///   model: a conflict that neither target nor corridor reasoning splits, whose place for agent
///   a (else for b) is a vertex at t, a wait over [t, t+1] or an edge of one timestep entered at
///   t, splits into "a is at that place then" (a positive constraint, ConstraintKind::Positive:
///   ConstraintTable::requireVertex at t, and at t + 1 for a motion) and a's ordinary negative
///   constraint. The positive branch keeps a's path; every other agent must keep off each state
///   and motion the conflict checker says conflicts with a there (momentReservations in
///   solvers/reservation.hpp, so at r >= 2 the whole footprint neighbourhood, not only b's
///   place), and those whose paths do not are replanned (the child's cost adds their rises; it
///   never bypasses). The branches share no solution and cover all of the node's. Sipp hands
///   tables with positive constraints to space-time A*. The heuristics stay admissible: MDDs,
///   pair dependencies and WDG weights are computed from an agent's constraints at its own
///   constraint node (a subset of its constraints at the node) at its current cost.
///   Measured in cbsh (peer_table, r = 1, scenarios 1-3 of the five maps of issue 13, 30 s of
///   CPU, one run each, load average 2-3 on 2 cores): the same medians as without it, one
///   scenario better on room-32-32-4 (32 instead of 28 agents) and on den312d (44 instead of
///   40), one worse on maze-32-32-2 (24 instead of 28); on the 199 instances both solved, 0.41 of
///   the nodes in 0.63 of the CPU time (empty-32-32 0.12, random-32-32-10 0.58, den312d 0.69 of
///   the CPU time, but room 1.51 and maze 1.90). The positive constraint goes to the conflict's
///   first agent; giving it to the second instead was worse on random-32-32-10 and den312d
///   (e.g. 16,061 nodes instead of 1,789 on random scenario 2 with 76 agents).
///
/// - "rectangle_reasoning" (Li, Harabor, Stuckey, Ma, Koenig, "Symmetry-Breaking Constraints
///   for Grid-Based Multi-Agent Path Finding", AAAI 2019), on 4-connected lattice roadmaps with
///   unit edges at any resolution (solvers/rectangle_reasoning.hpp): two agents whose paths
///   start as Manhattan paths from starts at one distance from a rectangle cross it at equal
///   times, so every solution has one of them keep off its side of the rectangle's far corner
///   at the earliest times it could be there (barrier constraints, ConstraintKind::Barrier). A
///   conflict that neither target nor corridor reasoning splits splits into the two barriers
///   when both current paths break theirs. With MDDs (prioritize_conflicts or a heuristic),
///   every conflict that is not cardinal gets its best rectangle, and one whose barriers both
///   raise their agent's cost counts as cardinal (one that raises one, as semi-cardinal); with
///   prioritize_conflicts, rectangle conflicts go after target and corridor conflicts and before
///   the others among equally cardinal ones. Unlike the published version (which starts the
///   rectangle at MDD singletons), the rectangle starts at the agents' start vertices, where the
///   Manhattan bound holds for every path below the node. It applies at r >= 2 too (a meeting
///   at one vertex is a collision there as well), but footprints collide on neighbouring
///   vertices before the agents meet, so it prunes less. Roadmaps that are not such lattices
///   (PRMs, lattices with diagonal or longer edges) never get a rectangle.
///   Measured in cbsh (peer_table, r = 1, scenarios 1-3 of the five maps of issue 13, 30 s of
///   CPU, one run, load average about 2 on 2 cores): the medians of the largest k solved rose
///   from 76 to 84 on random-32-32-10, from 48 to 56 on den312d and from 100 to 120 on
///   empty-32-32, and stayed 36 on room-32-32-4 and 24 on maze-32-32-2; at r = 2 (scenarios
///   1-2) from 50 to 72 on random-32-32-10 and from 22 to 24 on den312d, the others unchanged;
///   at r = 4 no median changed. Applying only rectangles
///   with cost-raising barriers was worse (mrmp solve -s cbsh, 12 instances at the frontier of
///   random-32-32-10 and den312d, 20 s each, one run: 10 solved with every rectangle, 9 with
///   those that have at least one cost-raising barrier, 6 with those that have two, 7 without
///   rectangle reasoning).

/// Registry name "cbsh": this class with prioritize_conflicts, bypass, heuristic=wdg,
/// target_reasoning, corridor_reasoning, disjoint_splitting and rectangle_reasoning. With
/// dg instead of wdg it was the best combination measured first (random-32-32-10, room-32-32-4,
/// maze-32-32-2 at r = 1 and 2, scenarios 1-2, 10 to 30 agents, 20 s each, one run on a loaded
/// machine): it solved 27 of 28 instances (vanilla 23, prioritisation or bypass alone 23-25, cg
/// or dg alone 24, all three with cg 26) and, on the 23 that all solved, expanded 0.04 of
/// vanilla's nodes in 0.18 of its CPU time (with cg instead of dg: 0.16; each option alone:
/// 0.31 - 0.73). wdg then replaced dg (random-32-32-10 at r = 1, scenarios 1-2 with 20, 25, 30
/// agents and 3-5 with 30; room-32-32-4 at r = 1, scenarios 1-2 with 20, 25, 30 and 3-5 with 20,
/// 25; 20 s each, one run, load average 2-4.6 on 2 shared cores): the same 16 of 21 instances
/// solved, never more nodes, and on the 16 together 0.28 of dg's nodes in 0.61 of its CPU time
/// (process start included); the gain is on room-32-32-4's larger trees (0.14 - 0.18 of the
/// nodes in 0.24 - 0.5 of the CPU time where dg needs thousands of nodes), while on
/// random-32-32-10 the node counts were equal. wdg alone also solved one instance that dg alone
/// did not. target_reasoning was added last (peer_table, --clock cpu, 10 s of CPU per instance,
/// scenarios 1-2, one run each, load average 3-7 on 2 shared cores): the largest k solved
/// (median of the scenarios) rose from 64 to 82 on random-32-32-10 (scenario 1: 56 -> 92) and
/// from 22 to 24 on maze-32-32-2, and stayed 44 on den312d and 28 on room-32-32-4; on the 79
/// instances both solved, 0.46 of the nodes in 0.71 of the CPU time (random 0.30 / 0.26, room
/// 0.17 / 0.11, maze 0.17 / 0.25, but den312d 1.49 / 1.56: scenario 1 with 20 - 32 agents
/// needs about 2,160 nodes instead of 272). Preferring only cardinal target conflicts avoids
/// that loss (272 nodes again) but needs about twice the nodes on random-32-32-10 (scenario 1
/// with 80 agents: 2,042 instead of 1,090; scenario 2 with 50: 956 instead of 379), so every
/// target conflict goes first. Without the preference (target branches only), the cells were the
/// same as without target reasoning and one room instance was lost, with 0.91 of the nodes in 0.95
/// of the CPU time. The WDG's pair budget "wdg_nodes" went from 64 to 4 then: on six instances at
/// r = 1 (`mrmp solve -s cbsh`, 20 s, one run, load average 4 on 2 shared cores: empty-32-32
/// scenario 1 with 72 agents and scenario 3 with 40, random-32-32-10 scenario 1 with 92,
/// room-32-32-4 scenario 1 with 32, den312d scenario 1 with 48, maze-32-32-2 scenario 1 with
/// 24), 64 ran out of time on the empty map with 72 agents (6,701 nodes; on that map every
/// weight is 1, so each pair's search only costs) where 4 solved it in 5.6 s (8,937 nodes, as
/// many as dg's 3.8 s), and 4 was faster on the five others too (0.26 - 0.93 of 64's time),
/// with 1.0 - 1.05 of its nodes; 2 lost most of the WDG's gain (room and maze: 602 and 1,084
/// nodes, as with dg, against 442 and 308), 8 and 16 were in between (7.7 and 11.4 s on the
/// empty map).
///
/// Low level: "low_level" = astar (default: the study's constraint trees) or sipp
/// (solvers/sipp.hpp: paths of the same optimal costs, so the same solution costs, with far fewer
/// expansions where an agent must wait; ties between equal-cost paths may differ, so the trees
/// may too).
///
/// Guarantees: optimal (minimum sum of costs) under the conflict model, and complete for
/// solvable instances given enough time (with "ll_max_expansions" = 0), with or without the
/// improvements.
///
/// Status: `solved`; `infeasible` when a goal is unreachable from its start, or when the
/// constraint tree runs out of nodes (a proof that no solution exists under the conflict model;
/// instances without a solution usually run into the time or node limit instead, as the tree
/// is infinite); `exhausted` instead of `infeasible` when a low-level search was cut by
/// "ll_max_expansions" (the tree was not searched completely); `timeout`, `node_limit`,
/// `interrupted` from the Termination.

#include <string>

#include "mrmp/solvers/cbs_heuristic.hpp"
#include "mrmp/solvers/solver.hpp"
#include "mrmp/solvers/space_time_astar.hpp"

namespace mrmp {

/// CBS (registry names "cbs" and, with the improvements on, "cbsh").
class CbsSolver : public Solver {
 public:
  /// Parameters of CBS.
  struct Params {
    LowLevelParams low_level;     ///< "ll_max_expansions", "low_level" (astar | sipp)
    bool conflict_ties = true;    ///< "hl_conflict_ties": equal-cost nodes by conflicting pairs
    bool avoidance_table = true;  ///< "ll_cat": low-level ties by conflicts with other paths
    bool prioritize_conflicts = false;            ///< "prioritize_conflicts": cardinal first
    bool bypass = false;                          ///< "bypass": adopt equal-cost better paths
    CbsHeuristic heuristic = CbsHeuristic::None;  ///< "heuristic": none, cg, dg or wdg
    bool target_reasoning = false;                ///< "target_reasoning": length constraints
    bool corridor_reasoning = false;              ///< "corridor_reasoning": range constraints
    bool disjoint_splitting = false;              ///< "disjoint_splitting": positive constraints
    bool rectangle_reasoning = false;             ///< "rectangle_reasoning": barriers
    /// "wdg_nodes": high-level nodes of each pair's two-agent CBS (heuristic=wdg only; >= 1).
    std::uint64_t wdg_nodes = detail::CbsReasoner::kDefaultPairNodeBudget;

    /// Reads key/value pairs; throws InputError for an unknown key or a bad value.
    static Params fromList(const ParamList& list);
    /// Reads key/value pairs over `defaults`; throws InputError for an unknown key or a bad
    /// value, naming `solver`.
    static Params fromList(const ParamList& list, const Params& defaults,
                           const std::string& solver);
    /// The defaults of "cbsh": prioritize_conflicts, bypass, heuristic=wdg, target_reasoning,
    /// corridor_reasoning, disjoint_splitting, rectangle_reasoning.
    static Params cbsh();
    /// The parameters as key/value pairs; the improvements are listed only when on.
    ParamList toList() const;
  };

  CbsSolver() = default;
  /// A CBS with `params`, reporting `name` as its registry name.
  explicit CbsSolver(const Params& params, std::string name = "cbs")
      : params_(params), name_(std::move(name)) {}

  std::string name() const override { return name_; }
  ParamList params() const override { return params_.toList(); }
  SolveResult solve(const SolveInput& input) override;

 private:
  Params params_;
  std::string name_ = "cbs";
};

}  // namespace mrmp
