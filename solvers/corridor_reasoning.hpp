#pragma once
/// \file
/// Corridor symmetry reasoning for CBS on any roadmap (Li, Gange, Harabor, Stuckey, Ma, Koenig,
/// "New Techniques for Pairwise Symmetry Breaking in Multi-Agent Path Finding", ICAPS 2020),
/// generalised from grids to our roadmaps and conflict model.
///
/// A corridor is a maximal chain c_1 .. c_k of vertices of degree 2 (two neighbours, reached by
/// edges both ways), between two distinct end vertices x (next to c_1) and y (next to c_k) that
/// are not of degree 2; L = k + 1 is the chain's length in edges. Two agents crossing it in
/// opposite directions at overlapping times must either be at one vertex at one time or swap
/// along one edge (their positions along the chain change by at most one per timestep), so when
/// the conflict model says both collide - checked for every vertex and edge of the corridor and
/// the two agents' robot types, with unit edge durations - the crossings cannot overlap.
///
/// For agents a (start outside the corridor and not at y) and b (start outside and not at x),
/// with t_a a lower bound on a's earliest visit to y, t_b on b's to x, and t'_a, t'_b the same
/// without entering the corridor's interior: every pair of conflict-free paths has a not at y at
/// any time in [0, T_a] or b not at x at any time in [0, T_b], with T_a = min(t'_a - 1, t_b + L)
/// and T_b = min(t'_b - 1, t_a + L). (Both visits in range force a to cross from x to y and b
/// from y to x, as a first visit earlier than t' must come through the corridor; crossings that
/// do not overlap in time end one after the other, and the later one then ends after t + L.)
/// The two range constraints are the branches of a corridor conflict; the reasoner proposes them
/// only when the current paths break both, so both children differ from the node.
///
/// The bounds t and t' are the earliest times the agent can be there under its constraints of
/// the node (every path below the node meets them): a space-time A* from its start that ends at
/// the first allowed state at the end vertex (the end's own later constraints do not matter, and
/// length constraints, which concern the agent's goal, are left out). Their time counts in the
/// statistics' conflicts_s, not in the low level's figures.

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include "mrmp/conflict.hpp"
#include "mrmp/conflict_checker.hpp"
#include "mrmp/constraint.hpp"
#include "mrmp/instance.hpp"
#include "mrmp/path.hpp"
#include "mrmp/solvers/constraint_table.hpp"
#include "mrmp/solvers/distance_table.hpp"
#include "mrmp/solvers/space_time_astar.hpp"
#include "mrmp/termination.hpp"

namespace mrmp::detail {

/// The corridors of one roadmap.
class CorridorMap {
 public:
  /// No corridor.
  static constexpr std::uint32_t kNone = std::uint32_t(-1);

  /// One corridor: its interior chain, and its ends next to chain.front() and chain.back().
  struct Corridor {
    std::vector<VertexId> chain;
    VertexId end[2] = {kNoVertex, kNoVertex};
    bool unit = true;  ///< every edge between the ends has duration 1
    /// Length in edges from one end to the other.
    Timestep length() const noexcept { return Timestep(chain.size()) + 1; }
  };

  /// Finds every corridor of `roadmap`.
  explicit CorridorMap(const Roadmap& roadmap);

  /// The corridor whose interior holds v, or kNone.
  std::uint32_t corridorOf(VertexId v) const noexcept { return corridor_of_[v]; }
  /// Corridor `id`.
  const Corridor& corridor(std::uint32_t id) const noexcept { return corridors_[id]; }
  /// Number of corridors.
  std::size_t size() const noexcept { return corridors_.size(); }

 private:
  std::vector<std::uint32_t> corridor_of_;
  std::vector<Corridor> corridors_;
};

/// Corridor reasoning within one CBS search (not thread-safe; one per solve).
class CorridorReasoner {
 public:
  CorridorReasoner(const Instance& instance, const ConflictChecker& conflicts);
  ~CorridorReasoner();

  /// The corridor branches of `conflict` in `solution`: a range constraint for each agent
  /// (ConstraintKind::Range), or nothing when the conflict is not two agents crossing one
  /// corridor of a shared roadmap in opposite directions, with current paths that break both.
  /// Whether `conflict` is between two agents on one roadmap, one inside a corridor and the
  /// other inside it or at its ends, neither starting inside it, under a conflict model that
  /// allows corridor reasoning there (cheap: no search; branches() may still find nothing).
  bool inCorridor(const Conflict& conflict);

  /// `add(a, table)` adds agent a's constraints of the node to `table`, except its length
  /// constraints; the bounds' searches check `termination`.
  using AddConstraints = std::function<void(AgentId, ConstraintTable&)>;
  std::optional<std::array<Constraint, 2>> branches(const Conflict& conflict,
                                                    const Solution& solution,
                                                    const AddConstraints& add,
                                                    const Termination& termination);

 private:
  struct RoadmapCorridors;
  // The corridor of a conflict as inCorridor() defines it, or CorridorMap::kNone.
  std::uint32_t corridorOfConflict(const Conflict& conflict);
  RoadmapCorridors& corridorsOf(const Roadmap& roadmap);
  // Whether agents a and b collide on every vertex and when swapping on every edge of corridor
  // `id` (cached per pair of robot types).
  bool pointConflicts(RoadmapCorridors& rc, std::uint32_t id, AgentId a, AgentId b);
  // The earliest time a can be at `target` under its constraints (and without entering corridor
  // `avoid`'s interior unless kNone), or a lower bound on it; kNever when it never can.
  Timestep travelTime(RoadmapCorridors& rc, AgentId a, VertexId target, std::uint32_t avoid,
                      const AddConstraints& add, const Termination& termination);
  // The distance table to `target` (cached, within a memory budget).
  const DistanceTable& distancesTo(RoadmapCorridors& rc, const Roadmap& roadmap, VertexId target);
  static constexpr std::size_t kDistanceEntries = std::size_t(1) << 24;
  // The corridor holding `place` (its interior vertex, or an edge with an interior end).
  std::uint32_t corridorAt(const RoadmapCorridors& rc, const Roadmap& roadmap,
                           const Place& place) const noexcept;

  const Instance& instance_;
  const ConflictChecker& conflicts_;
  std::unordered_map<const Roadmap*, std::unique_ptr<RoadmapCorridors>> by_roadmap_;
  ConstraintTable table_;
  SpaceTimeAStar astar_;
};

}  // namespace mrmp::detail
