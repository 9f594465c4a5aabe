#pragma once
/// \file
/// Safe-interval path planning: the low-level search over (vertex, safe interval).

#include <cstdint>
#include <utility>
#include <vector>

#include "mrmp/path.hpp"
#include "mrmp/roadmap.hpp"
#include "mrmp/solvers/conflict_avoidance_table.hpp"
#include "mrmp/solvers/constraint_table.hpp"
#include "mrmp/solvers/distance_table.hpp"
#include "mrmp/solvers/space_time_astar.hpp"
#include "mrmp/termination.hpp"

namespace mrmp {

/// SIPP: Phillips, Likhachev, "SIPP: Safe interval path planning for dynamic environments",
/// ICRA 2011, on any roadmap with integer edge durations and a ConstraintTable; with a
/// ConflictAvoidanceTable, the soft-constraint intervals of SIPPS (Li, Chen, Harabor, Stuckey,
/// Koenig, "MAPF-LNS2: Fast repairing for multi-agent path finding via large neighborhood
/// search", AAAI 2022).
///
/// A safe interval of a vertex is a maximal run of times at which the agent may be there and
/// may wait from each time to the next: the table's vertex entries cut it out, its wait entries
/// split it. States are (vertex, safe interval) with the earliest arrival time; an edge of
/// duration d may be started at t iff the table allows it (ConstraintTable::edgeForbidden), and
/// a successor is generated for every safe interval of the edge's target it can reach, at its
/// earliest arrival. Since the agent may wait anywhere inside an interval, the earliest arrival
/// dominates later ones, so the search is exactly optimal: its paths cost the same as
/// SpaceTimeAStar's for the same query (same cost function, same heuristic, same goal rule: a
/// path ends only when nothing forbids staying at the goal forever). Equal-f ties that would
/// hide an earlier arrival are resolved by reopening a state reached earlier than when it was
/// expanded.
///
/// After the table's lastTime() (and the avoidance table's) nothing depends on time; a vertex
/// where waiting is forbidden from some time on gets one interval per time up to there, then a
/// single "pass through only" interval for all later times (an earlier arrival there dominates:
/// the future is the same), so the number of states is finite and a query without a solution
/// returns NoPath.
///
/// Tie-breaking: with an avoidance table, intervals are further split wherever its counts at
/// the vertex change (SIPPS's soft intervals; consecutive pieces are joined by waiting), and a
/// state carries the conflicts counted along its waits and moves; among states of equal f the
/// fewer conflicts go first, then the smaller arrival + distance to the goal (the earliest the
/// goal could be reached from there, ignoring the table), then the closer to the goal, then the
/// earlier arrival, then the newer. The states of a state's earlier arrival have smaller
/// arrival + distance than its later arrival (the distances are consistent), so earlier
/// arrivals tend to come first and few expanded states are reopened: a plateau without a path
/// (the goal taken by another agent just when this one could enter it) takes a fraction of the
/// expansions that ordering by distance alone took (which re-expanded its states several times
/// each as earlier arrivals turned up). A goal state generated at the f and the conflicts of the
/// state being expanded ends the search at once (nothing left can be cheaper, or as cheap with
/// fewer conflicts), so on a plateau where the agent waits for its goal (f is the goal's free time
/// for every state that can still make it) the search stops at the first state along a
/// shortest path from which it can wait and then enter the goal, instead of sweeping the
/// plateau by time. Unlike SpaceTimeAStar this does not always find the path with the fewest
/// conflicts among the optimal ones (an edge's soft conflicts at the earliest departure are not
/// traded for a later departure inside the same interval); costs are unaffected.
///
/// A table with a length constraint (ConstraintTable::earliestArrival() > 0) is searched by
/// space-time A* instead, with the same cost: the constraint asks for the final stay at the goal
/// to begin no earlier than goalFreeFrom(), and a safe interval keeps one arrival, so an early
/// pass through the goal would hide the later arrival there.
///
/// Deadlines and stop flags are checked every 256 expansions; LowLevelParams::max_expansions
/// bounds the expansions. One object can run many searches; it keeps its buffers.
class Sipp {
 public:
  explicit Sipp(const LowLevelParams& params = {}) : params_(params), length_astar_(params) {}

  /// Finds a path on `roadmap` from `start` to `distances.goal()` that respects `table`,
  /// breaking ties with `avoid` when given (same contract as SpaceTimeAStar::search).
  LowLevelResult search(const Roadmap& roadmap, VertexId start, const DistanceTable& distances,
                        const ConstraintTable& table, const Termination& termination,
                        const ConflictAvoidanceTable* avoid = nullptr);

 private:
  struct Interval {
    Timestep lo, hi;               // hi == kNever: unbounded
    std::uint32_t step_conflicts;  // avoidance-table count of one wait inside the interval
    bool can_wait;                 // false: the agent must leave at its arrival time
    bool joins_next;               // the next interval of the vertex follows by waiting
  };
  struct Span {
    std::uint32_t begin, end;  // the vertex's intervals, by increasing time
  };
  struct Node {
    VertexId vertex;
    EdgeId edge;  // the edge that led here, kNoEdge for the root or a wait into this interval
    Timestep time;
    std::uint32_t interval;
    std::uint32_t parent;
    std::uint32_t conflicts;
  };
  struct OpenEntry {
    Timestep f;
    std::uint32_t conflicts;
    Timestep distance;  // to the goal, ignoring time
    Timestep time;      // the arrival
    std::uint32_t node;
  };

  // A vertex's, edge's or wait's entries in the table: the latest of its timed entries (a list
  // through links_), the first time of its permanent one, and its timed entries sorted, once
  // needed (a range of sorted_; only ids with timed entries are sorted, so an id's range is
  // reset with its entries).
  struct Entries {
    std::uint32_t head = std::uint32_t(-1);
    Timestep permanent = kNever;
    std::uint32_t sorted_begin = std::uint32_t(-1), sorted_end = 0;
  };
  struct Link {
    Timestep t;
    std::uint32_t next;
  };

  void indexTable(const Roadmap& roadmap, const ConstraintTable& table);
  // The entries of id (of kind k); the arrays grow only when the table has entries of a kind.
  Entries& entriesOf(int k, std::uint32_t id) noexcept {
    return id < entries_[k].size() ? entries_[k][id] : no_entries_;
  }
  void sortedTimes(Entries& entries);
  const Timestep* sortedBegin(const Entries& e) const noexcept {
    return sorted_.data() + (e.head == std::uint32_t(-1) ? 0 : e.sorted_begin);
  }
  const Timestep* sortedEnd(const Entries& e) const noexcept {
    return sorted_.data() + (e.head == std::uint32_t(-1) ? 0 : e.sorted_end);
  }
  Span intervalsOf(VertexId v);
  Timestep earliestDeparture(EdgeId e, Timestep from, Timestep to);

  LowLevelParams params_;
  SpaceTimeAStar length_astar_;  // for tables with a length constraint
  const ConstraintTable* table_ = nullptr;
  const ConflictAvoidanceTable* avoid_ = nullptr;
  Timestep horizon_ = 0;  // from here on nothing depends on time
  // Per kind (ConstraintTable::EntryKind) and id, dense over the roadmap's vertices or edges;
  // touched_ lists the ids whose entries are not the defaults, to reset them.
  std::vector<Entries> entries_[3];
  Entries no_entries_;  // of every id beyond an array (never changed: it has no timed entries)
  std::vector<std::uint32_t> touched_[3];
  std::vector<Link> links_;             // the table's timed entries, one list per kind and id
  std::vector<Timestep> sorted_;        // sorted timed entries of the ids that needed them
  std::vector<std::uint32_t> span_of_;  // vertex -> index into spans_, or none
  std::vector<VertexId> span_vertex_;   // spans_[i] is span_vertex_[i]'s
  std::vector<Span> spans_;
  std::vector<Interval> intervals_;
  std::vector<Interval> split_;
  std::vector<std::uint32_t> best_;  // interval -> its current node
  std::vector<Node> nodes_;
  std::vector<char> closed_;
  std::vector<OpenEntry> open_;
  std::vector<Timestep> cuts_;
  std::vector<std::uint32_t> chain_;
};

}  // namespace mrmp
