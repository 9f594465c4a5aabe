#pragma once
/// \file
/// Soft information for the low-level search's tie-breaking: where the other agents are.

#include <cstdint>
#include <utility>
#include <vector>

#include "mrmp/path.hpp"
#include "solvers/detail/flat_hash.hpp"
#include "solvers/reservation.hpp"

namespace mrmp {

/// Conflict avoidance table (Standley 2010; used for tie-breaking in CBS by Sharon et al. 2015):
/// for the searching agent, how many other agents' paths each of its (vertex, time),
/// (edge, start time) and (wait, time) entries would collide with.
///
/// Its entries are Reservations (see reservationsFor): at resolution 1 these are the classic
/// same-vertex and same-edge occupancies, at higher resolutions and on other roadmaps they also
/// hold the neighbouring places the robots' geometry makes collide; agents resting at their
/// goals count from their arrival on. Entries can be removed again, so a table can follow a
/// changing set of paths (TeamView). The table only breaks ties between equally short paths,
/// so it never changes a solver's costs.
class ConflictAvoidanceTable {
 public:
  /// Empties the table.
  void clear();
  /// Counts each reservation once more.
  void add(const std::vector<Reservation>& reservations);
  /// Counts each reservation once less; they must have been added before.
  void remove(const std::vector<Reservation>& reservations);

  /// Number of entries for being at vertex v at time t.
  std::uint32_t atVertex(VertexId v, Timestep t) const noexcept {
    return count(key(kVertex, v), t);
  }
  /// Number of entries for starting edge e at time t.
  std::uint32_t onEdge(EdgeId e, Timestep t) const noexcept { return count(key(kEdge, e), t); }
  /// Number of entries for waiting at v over [t, t+1].
  std::uint32_t onWait(VertexId v, Timestep t) const noexcept { return count(key(kWait, v), t); }

  /// A time from which on every query answers the same at every time (-1 when empty).
  Timestep lastTime() const noexcept { return last_time_; }
  /// Whether the table has no entries.
  bool empty() const noexcept { return live_ == 0 && permanent_live_ == 0; }

 private:
  enum : std::uint32_t { kVertex = 0, kEdge = 1, kWait = 2 };
  static std::uint32_t key(std::uint32_t kind, std::uint32_t id) noexcept {
    return (kind << 30) | id;
  }
  static std::uint32_t keyOf(const Reservation& r) noexcept;
  static std::uint64_t timedKey(std::uint32_t k, Timestep t) noexcept {
    return (std::uint64_t(k) << 32) | std::uint32_t(t);
  }
  std::uint32_t count(std::uint32_t k, Timestep t) const noexcept;
  void update(const std::vector<Reservation>& reservations, int delta);
  void compact();

  detail::FlatMap64 timed_;      // timed key -> count (zero counts linger until compact())
  std::size_t live_ = 0;         // timed keys with a non-zero count
  detail::FlatMap64 permanent_;  // key -> index into lists_
  std::vector<std::vector<std::pair<Timestep, std::uint32_t>>> lists_;  // (from, count)
  std::size_t permanent_live_ = 0;
  Timestep last_time_ = -1;
};

}  // namespace mrmp
