#include "solvers/conflict_avoidance_table.hpp"

#include <algorithm>

namespace mrmp {

void ConflictAvoidanceTable::clear() {
  for (auto& heads : heads_) std::fill(heads.begin(), heads.end(), kEnd);
  pool_.clear();
  free_ = kEnd;
  live_ = 0;
  per_time_.clear();
}

void ConflictAvoidanceTable::add(const std::vector<Reservation>& reservations) {
  update(reservations, +1);
}

void ConflictAvoidanceTable::remove(const std::vector<Reservation>& reservations) {
  update(reservations, -1);
}

void ConflictAvoidanceTable::update(const std::vector<Reservation>& reservations, int delta) {
  for (const Reservation& r : reservations) {
    if (!r.permanent && r.t < 0) continue;  // before the start: never queried
    const Timestep t = std::max<Timestep>(r.t, 0);
    const int kind = r.kind == Reservation::Kind::Vertex ? kVertex
                     : r.kind == Reservation::Kind::Edge ? kEdge
                                                         : kWait;
    auto& heads = heads_[kind];
    if (r.id >= heads.size()) {
      if (delta < 0) continue;
      heads.resize(std::max<std::size_t>(r.id + 1, heads.size() * 3 / 2), kEnd);
    }
    std::uint32_t* link = &heads[r.id];
    while (*link != kEnd && !(pool_[*link].t == t && pool_[*link].permanent == r.permanent)) {
      link = &pool_[*link].next;
    }
    if (delta > 0) {
      if (*link != kEnd) {
        ++pool_[*link].count;
      } else {
        std::uint32_t i = free_;
        if (i != kEnd) {
          free_ = pool_[i].next;
          pool_[i] = Entry{t, 1, heads[r.id], r.permanent};
        } else {
          i = std::uint32_t(pool_.size());
          pool_.push_back(Entry{t, 1, heads[r.id], r.permanent});
        }
        heads[r.id] = i;
      }
      if (std::size_t(t) >= per_time_.size()) per_time_.resize(std::size_t(t) + 1, 0);
      ++per_time_[t];
      ++live_;
    } else if (*link != kEnd) {
      const std::uint32_t i = *link;
      if (--pool_[i].count == 0) {
        *link = pool_[i].next;
        pool_[i].next = free_;
        free_ = i;
      }
      --per_time_[t];
      --live_;
      while (!per_time_.empty() && per_time_.back() == 0) per_time_.pop_back();
    }
  }
}

}  // namespace mrmp
