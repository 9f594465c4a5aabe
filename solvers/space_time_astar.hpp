#pragma once
/// \file
/// The low-level search shared by every solver: A* over (vertex, time).

#include <cstdint>
#include <vector>

#include "mrmp/path.hpp"
#include "mrmp/roadmap.hpp"
#include "mrmp/solvers/conflict_avoidance_table.hpp"
#include "mrmp/solvers/constraint_table.hpp"
#include "mrmp/solvers/detail/flat_hash.hpp"
#include "mrmp/solvers/distance_table.hpp"
#include "mrmp/termination.hpp"

namespace mrmp {

/// Which low-level search a solver runs (both find paths of the same, optimal cost).
enum class LowLevelKind : std::uint8_t {
  AStar,  ///< SpaceTimeAStar: states (vertex, time)
  Sipp,   ///< Sipp: states (vertex, safe interval); far fewer states where agents must wait
  /// Per agent: AStar on a lattice of spacing >= 1 (a MovingAI grid at resolution 1, where few
  /// places conflict and A* measured faster), Sipp on every other roadmap.
  Auto,
};

/// The search `kind` runs on `roadmap` (Auto resolved; AStar and Sipp as they are).
LowLevelKind resolveLowLevel(LowLevelKind kind, const Roadmap& roadmap) noexcept;

/// Parameters of the low-level search.
struct LowLevelParams {
  std::uint64_t max_expansions = 0;         ///< per search; 0 = unlimited
  LowLevelKind kind = LowLevelKind::AStar;  ///< the search SolveSession runs
};

/// Outcome of one low-level search.
enum class LowLevelStatus : std::uint8_t {
  Found,           ///< an optimal path was found
  NoPath,          ///< no path satisfies the table (proven)
  Stopped,         ///< the termination condition fired
  ExpansionLimit,  ///< LowLevelParams::max_expansions was reached
};

/// A path and the search effort that found it.
struct LowLevelResult {
  LowLevelStatus status = LowLevelStatus::NoPath;
  Path path;  ///< when Found: from the start at time 0 to the goal, trailing waits removed
  std::uint64_t expanded = 0;
  std::uint64_t generated = 0;
};

/// Space-time A* (Silver 2005) on any roadmap with integer edge durations.
///
/// States are (vertex, time); actions are waits of one timestep and edges of their durations;
/// the cost of a path is its arrival time at the goal (sum-of-costs objective). The heuristic is
/// the exact distance to the goal (a DistanceTable), raised to the earliest time the goal may
/// be kept, so it is consistent and the first goal state expanded is optimal. A path ends only
/// when nothing forbids staying at the goal forever (ConstraintTable::goalFreeFrom()).
///
/// Termination: after the table's lastTime() every state is time-independent, so states with
/// later times are merged with their vertex; the search space is finite and a query without a
/// solution returns NoPath. Deadlines and stop flags are checked every 1024 expansions.
/// Ties between states of equal f go to fewer conflicts with the other agents recorded in an
/// optional ConflictAvoidanceTable, then to the deeper state, then to the newer one.
/// One object can run many searches; it keeps its buffers.
class SpaceTimeAStar {
 public:
  explicit SpaceTimeAStar(const LowLevelParams& params = {}) : params_(params) {}

  /// Finds a path on `roadmap` from `start` to `distances.goal()` that respects `table`,
  /// breaking ties with `avoid` when given.
  LowLevelResult search(const Roadmap& roadmap, VertexId start, const DistanceTable& distances,
                        const ConstraintTable& table, const Termination& termination,
                        const ConflictAvoidanceTable* avoid = nullptr);

 private:
  struct Node {
    VertexId vertex;
    Timestep time;
    std::uint32_t parent;
    std::uint32_t conflicts;
  };
  struct OpenEntry {
    Timestep f;
    std::uint32_t conflicts;
    Timestep h;
    std::uint32_t node;
  };

  LowLevelParams params_;
  std::vector<Node> nodes_;
  std::vector<OpenEntry> open_;
  detail::FlatMap64 seen_;  // (vertex, merged time) -> node
  std::vector<char> closed_;
};

}  // namespace mrmp
