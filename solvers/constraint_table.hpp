#pragma once
/// \file
/// What one low-level search may not do: CBS constraints and reservations of other agents.

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "mrmp/constraint.hpp"
#include "mrmp/ids.hpp"
#include "mrmp/roadmap.hpp"
#include "mrmp/solvers/detail/flat_hash.hpp"

namespace mrmp {

/// Forbidden (vertex, time), (edge, start time) and (wait, time) entries for one agent, each
/// either at one time or from a time on ("permanent", e.g. another agent resting at its goal).
///
/// Every restriction reduces to these three: being at a vertex at t; starting to traverse an
/// edge at t (which covers all its interior states and motions); waiting at a vertex over
/// [t, t+1]. After lastTime() the table no longer changes with time. Ids must be below 2^30;
/// entries at negative times are ignored.
class ConstraintTable {
 public:
  /// An empty table for an agent whose goal is `goal`.
  explicit ConstraintTable(VertexId goal = kNoVertex) : goal_(goal) {}

  /// Empties the table and sets the agent's goal.
  void reset(VertexId goal);

  /// Forbids being at v at time t.
  void forbidVertex(VertexId v, Timestep t);
  /// Forbids starting edge e at time t.
  void forbidEdge(EdgeId e, Timestep t);
  /// Forbids waiting at v over [t, t+1].
  void forbidWait(VertexId v, Timestep t);
  /// Forbids being at v at any time >= t.
  void forbidVertexFrom(VertexId v, Timestep t);
  /// Forbids starting edge e at any time >= t.
  void forbidEdgeFrom(EdgeId e, Timestep t);
  /// Forbids waiting at v over [t', t'+1] for every t' >= t.
  void forbidWaitFrom(VertexId v, Timestep t);
  /// Requires the agent's arrival at its goal (the time its final stay there begins) to be
  /// later than t, without forbidding anything: the agent may pass through, or wait at, its
  /// goal at or before t, but not stay there for good from t on (a length constraint of target
  /// reasoning). Raises goalFreeFrom() to t + 1 and lastTime() to t. Honoured by SpaceTimeAStar
  /// and Mdd (whose goal tests require the arrival, not merely the presence at the goal, to be
  /// at least goalFreeFrom()); Sipp, whose safe intervals keep one arrival each, hands such a
  /// table to SpaceTimeAStar.
  void requireArrivalAfter(Timestep t);
  /// Adds a CBS constraint (of this table's agent) on `roadmap`: a vertex, edge or wait
  /// constraint, a range constraint (one vertex at every time in [0, t]), a positive
  /// constraint (requireVertex at t, and at t + 1 for a move), a barrier (a vertex constraint
  /// for each lattice point of its segment; throws std::invalid_argument off a lattice or off a
  /// row or column), or a length constraint (requireArrivalAfter). What a positive constraint asks
  /// of the other agents is not added here: it needs the conflict model (momentReservations in
  /// reservation.hpp). Throws std::invalid_argument for an edge constraint on a non-edge and for
  /// ConstraintKind::AvoidResting, which needs the conflict model (addResting in reservation.hpp).
  void add(const Constraint& c, const Roadmap& roadmap);

  /// Requires being at v at time t (a positive constraint of disjoint splitting): every other
  /// vertex is forbidden at t (all of them when two requirements at t differ), and the goal (if
  /// the table has one) is not free before t + 1 unless v is the goal. Raises lastTime() to t.
  /// Honoured by SpaceTimeAStar and Mdd; Sipp hands such a table to SpaceTimeAStar.
  void requireVertex(VertexId v, Timestep t);
  /// Whether the table has requireVertex entries.
  bool hasRequirements() const noexcept { return !required_.empty(); }

  /// Whether being at v at time t is forbidden.
  bool vertexForbidden(VertexId v, Timestep t) const noexcept {
    return check(key(kVertex, v), t) || (!required_.empty() && requirementForbids(v, t));
  }
  /// Whether starting edge e at time t is forbidden.
  bool edgeForbidden(EdgeId e, Timestep t) const noexcept { return check(key(kEdge, e), t); }
  /// Whether waiting at v over [t, t+1] is forbidden.
  bool waitForbidden(VertexId v, Timestep t) const noexcept { return check(key(kWait, v), t); }

  /// Latest time mentioned by any entry (-1 when empty): from lastTime() + 1 on, every query
  /// answers the same at every time.
  Timestep lastTime() const noexcept { return last_time_; }
  /// Earliest time from which the agent may stay at its goal forever (kNever if never): after
  /// the entries at its goal and no earlier than earliestArrival(). A path's arrival time must
  /// be at least this.
  Timestep goalFreeFrom() const noexcept {
    return goal_blocked_ ? kNever : std::max(goal_last_ + 1, earliest_arrival_);
  }
  /// The earliest arrival the length constraints allow (0 without any).
  Timestep earliestArrival() const noexcept { return earliest_arrival_; }
  /// Whether the table has no entries (length constraints do not count; requirements do).
  bool empty() const noexcept { return timed_.empty() && permanent_.empty() && required_.empty(); }
  /// Number of entries (requirements included).
  std::size_t size() const noexcept { return timed_.size() + permanent_.size() + required_.size(); }

  /// What an entry restricts.
  enum class EntryKind : std::uint8_t { Vertex, Edge, Wait };
  /// Calls f(kind, id, t, permanent) for every entry, in no particular order: the time of a
  /// timed entry, or the first time of a permanent one (for searches that index the table).
  template <class F>
  void forEachEntry(F&& f) const {
    timed_.forEach([&](std::uint64_t k, std::uint32_t) {
      const auto k32 = std::uint32_t(k >> 32);
      f(EntryKind(k32 >> 30), k32 & ((1u << 30) - 1), Timestep(std::uint32_t(k)), false);
    });
    permanent_.forEach([&](std::uint64_t k, std::uint32_t from) {
      const auto k32 = std::uint32_t(k);
      f(EntryKind(k32 >> 30), k32 & ((1u << 30) - 1), Timestep(from), true);
    });
  }

 private:
  // Keys: kind (2 bits) | id (30 bits); timed keys add the time in the low 32 bits.
  enum : std::uint32_t { kVertex = 0, kEdge = 1, kWait = 2 };
  static std::uint32_t key(std::uint32_t kind, std::uint32_t id) noexcept {
    return (kind << 30) | id;
  }
  static std::uint64_t timedKey(std::uint32_t k, Timestep t) noexcept {
    return (std::uint64_t(k) << 32) | std::uint32_t(t);
  }
  bool check(std::uint32_t k, Timestep t) const noexcept {
    if (!permanent_.empty()) {
      if (const auto* from = permanent_.find(k); from && t >= Timestep(*from)) return true;
    }
    return timed_.contains(timedKey(k, t));
  }
  void insert(std::uint32_t kind, std::uint32_t id, Timestep t, bool permanent);
  bool requirementForbids(VertexId v, Timestep t) const noexcept;
  void addBarrier(const Constraint& c, const Roadmap& roadmap);

  VertexId goal_;
  Timestep last_time_ = -1;
  Timestep goal_last_ = -1;
  Timestep earliest_arrival_ = 0;
  bool goal_blocked_ = false;
  detail::FlatMap64 permanent_;  // key -> earliest time
  detail::FlatMap64 timed_;      // timed keys
  // requireVertex entries (time, vertex; kNoVertex: conflicting requirements), sorted by time.
  std::vector<std::pair<Timestep, VertexId>> required_;
};

}  // namespace mrmp
