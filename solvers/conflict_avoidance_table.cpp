#include "mrmp/solvers/conflict_avoidance_table.hpp"

#include <algorithm>

namespace mrmp {

void ConflictAvoidanceTable::clear() {
  for (auto& heads : heads_) std::fill(heads.begin(), heads.end(), kEnd);
  for (auto& heads : permanent_heads_) std::fill(heads.begin(), heads.end(), kEnd);
  pool_.clear();
  free_ = kEnd;
  live_ = 0;
  per_time_.clear();
}

void ConflictAvoidanceTable::add(const std::vector<Reservation>& reservations) {
  for (const Reservation& r : reservations) update(r, +1);
}

void ConflictAvoidanceTable::remove(const std::vector<Reservation>& reservations) {
  // Latest first: a path's entries are then found at or near the heads of their lists.
  for (auto it = reservations.rbegin(); it != reservations.rend(); ++it) update(*it, -1);
}

void ConflictAvoidanceTable::update(const Reservation& r, int delta) {
  if (!r.permanent && r.t < 0) return;  // before the start: never queried
  const Timestep t = std::max<Timestep>(r.t, 0);
  const int kind = r.kind == Reservation::Kind::Vertex ? kVertex
                   : r.kind == Reservation::Kind::Edge ? kEdge
                                                       : kWait;
  auto& heads = r.permanent ? permanent_heads_[kind] : heads_[kind];
  if (r.id >= heads.size()) {
    if (delta < 0) return;
    heads.resize(std::max<std::size_t>(r.id + 1, heads.size() * 3 / 2), kEnd);
  }
  // Timed lists are sorted by decreasing time; permanent ones are short and unsorted. `prev`
  // is the entry before the place of time t (kEnd: the head), `cur` the entry there.
  std::uint32_t prev = kEnd, cur = heads[r.id];
  while (cur != kEnd && (r.permanent ? pool_[cur].t != t : pool_[cur].t > t)) {
    prev = cur;
    cur = pool_[cur].next;
  }
  const bool found = cur != kEnd && pool_[cur].t == t;
  if (delta > 0) {
    if (found) {
      ++pool_[cur].count;
    } else {
      std::uint32_t i = free_;
      if (i != kEnd) {
        free_ = pool_[i].next;
        pool_[i] = Entry{t, 1, cur};
      } else {
        i = std::uint32_t(pool_.size());
        pool_.push_back(Entry{t, 1, cur});
      }
      (prev == kEnd ? heads[r.id] : pool_[prev].next) = i;
    }
    if (std::size_t(t) >= per_time_.size()) per_time_.resize(std::size_t(t) + 1, 0);
    ++per_time_[t];
    ++live_;
  } else if (found) {
    if (--pool_[cur].count == 0) {
      (prev == kEnd ? heads[r.id] : pool_[prev].next) = pool_[cur].next;
      pool_[cur].next = free_;
      free_ = cur;
    }
    --per_time_[t];
    --live_;
    while (!per_time_.empty() && per_time_.back() == 0) per_time_.pop_back();
  }
}

}  // namespace mrmp
