#pragma once
/// \file
/// Soft information for the low-level search's tie-breaking: where the other agents are.

#include <array>
#include <cstdint>
#include <vector>

#include "mrmp/path.hpp"
#include "mrmp/solvers/reservation.hpp"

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
///
/// Layout: per vertex, edge and wait id a list of (time, count) entries, latest first, and a list
/// of permanent entries, reached through dense arrays of list heads (grown to the largest id
/// seen), so the entries of one path's neighbouring places sit close together in memory. Adding
/// a path (times increasing) and removing it (walked backwards) touch list heads.
class ConflictAvoidanceTable {
 public:
  /// Empties the table.
  void clear();
  /// Counts each reservation once more.
  void add(const std::vector<Reservation>& reservations);
  /// Counts each reservation once less; they must have been added before.
  void remove(const std::vector<Reservation>& reservations);

  /// Number of entries for being at vertex v at time t.
  std::uint32_t atVertex(VertexId v, Timestep t) const noexcept { return count(kVertex, v, t); }
  /// Number of entries for starting edge e at time t.
  std::uint32_t onEdge(EdgeId e, Timestep t) const noexcept { return count(kEdge, e, t); }
  /// Number of entries for waiting at v over [t, t+1].
  std::uint32_t onWait(VertexId v, Timestep t) const noexcept { return count(kWait, v, t); }

  /// The latest time of an entry (timed, or the start of a permanent one), -1 when empty: after
  /// it every query answers the same at every time.
  Timestep lastTime() const noexcept { return Timestep(per_time_.size()) - 1; }
  /// Whether the table has no entries.
  bool empty() const noexcept { return live_ == 0; }

  /// Calls f(t) for the time of every timed entry at vertex v or for waiting at v, and for the
  /// first time of every permanent one, in no particular order: atVertex(v, .) and onWait(v, .)
  /// change only at these times and one after them (for searches over time intervals).
  template <class F>
  void forEachTimeAt(VertexId v, F&& f) const {
    for (int kind : {int(kVertex), int(kWait)}) {
      for (const auto* heads : {&heads_[kind], &permanent_heads_[kind]}) {
        if (v >= heads->size()) continue;
        for (std::uint32_t i = (*heads)[v]; i != kEnd; i = pool_[i].next) f(pool_[i].t);
      }
    }
  }

 private:
  enum : int { kVertex = 0, kEdge = 1, kWait = 2 };
  static constexpr std::uint32_t kEnd = std::uint32_t(-1);
  struct Entry {
    Timestep t;  // the time, or for a permanent entry the first time
    std::uint32_t count;
    std::uint32_t next;  // next entry of the same list, or kEnd
  };

  std::uint32_t count(int kind, std::uint32_t id, Timestep t) const noexcept {
    std::uint32_t n = 0;
    if (const auto& heads = heads_[kind]; id < heads.size()) {
      for (std::uint32_t i = heads[id]; i != kEnd && pool_[i].t >= t; i = pool_[i].next) {
        if (pool_[i].t == t) {
          n += pool_[i].count;
          break;
        }
      }
    }
    if (const auto& heads = permanent_heads_[kind]; id < heads.size()) {
      for (std::uint32_t i = heads[id]; i != kEnd; i = pool_[i].next) {
        if (t >= pool_[i].t) n += pool_[i].count;
      }
    }
    return n;
  }
  void update(const Reservation& r, int delta);

  std::array<std::vector<std::uint32_t>, 3> heads_;            // per kind: id -> latest entry
  std::array<std::vector<std::uint32_t>, 3> permanent_heads_;  // per kind: id -> first entry
  std::vector<Entry> pool_;
  std::uint32_t free_ = kEnd;  // unused pool entries, linked through `next`
  std::size_t live_ = 0;
  std::vector<std::uint32_t> per_time_;  // live entries per time; its size is lastTime() + 1
};

}  // namespace mrmp
