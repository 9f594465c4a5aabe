#include "solvers/conflict_avoidance_table.hpp"

#include <algorithm>

namespace mrmp {

void ConflictAvoidanceTable::clear() {
  timed_.clear();
  live_ = 0;
  permanent_.clear();
  lists_.clear();
  permanent_live_ = 0;
  last_time_ = -1;
}

std::uint32_t ConflictAvoidanceTable::keyOf(const Reservation& r) noexcept {
  const std::uint32_t kind = r.kind == Reservation::Kind::Vertex ? kVertex
                             : r.kind == Reservation::Kind::Edge ? kEdge
                                                                 : kWait;
  return key(kind, r.id);
}

void ConflictAvoidanceTable::add(const std::vector<Reservation>& reservations) {
  update(reservations, +1);
}

void ConflictAvoidanceTable::remove(const std::vector<Reservation>& reservations) {
  update(reservations, -1);
  // Zero counts stay as keys; rebuild once they dominate so lookups stay fast.
  if (timed_.size() > 4 * live_ + 4096) compact();
}

void ConflictAvoidanceTable::update(const std::vector<Reservation>& reservations, int delta) {
  for (const Reservation& r : reservations) {
    const std::uint32_t k = keyOf(r);
    if (r.permanent) {
      const Timestep from = std::max<Timestep>(r.t, 0);
      auto [index, added] = permanent_.insert(k, std::uint32_t(lists_.size()));
      if (added) lists_.emplace_back();
      auto& list = lists_[*index];
      auto it = std::find_if(list.begin(), list.end(),
                             [&](const auto& entry) { return entry.first == from; });
      if (delta > 0) {
        if (it == list.end()) {
          list.emplace_back(from, 1);
          ++permanent_live_;
        } else {
          ++it->second;
        }
        last_time_ = std::max(last_time_, from);
      } else if (it != list.end() && --it->second == 0) {
        list.erase(it);
        --permanent_live_;
      }
    } else if (r.t >= 0) {
      if (delta > 0) {
        auto [c, added] = timed_.insert(timedKey(k, r.t), 0);
        if (*c == 0) ++live_;
        ++*c;
        last_time_ = std::max(last_time_, r.t);
      } else if (auto* c = timed_.find(timedKey(k, r.t)); c && *c > 0 && --*c == 0) {
        --live_;
      }
    }
  }
}

void ConflictAvoidanceTable::compact() {
  std::vector<std::pair<std::uint64_t, std::uint32_t>> kept;
  kept.reserve(live_);
  last_time_ = -1;
  timed_.forEach([&](std::uint64_t k, std::uint32_t c) {
    if (c == 0) return;
    kept.emplace_back(k, c);
    last_time_ = std::max(last_time_, Timestep(std::uint32_t(k)));
  });
  timed_.clear();
  for (const auto& [k, c] : kept) timed_.insert(k, c);
  for (const auto& list : lists_) {
    for (const auto& entry : list) last_time_ = std::max(last_time_, entry.first);
  }
}

std::uint32_t ConflictAvoidanceTable::count(std::uint32_t k, Timestep t) const noexcept {
  std::uint32_t n = 0;
  if (const auto* c = timed_.find(timedKey(k, t))) n += *c;
  if (permanent_live_ > 0) {
    if (const auto* index = permanent_.find(k)) {
      for (const auto& [from, c] : lists_[*index]) {
        if (t >= from) n += c;
      }
    }
  }
  return n;
}

}  // namespace mrmp
