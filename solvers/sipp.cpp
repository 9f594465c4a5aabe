#include "mrmp/solvers/sipp.hpp"

#include <algorithm>

namespace mrmp {
namespace {

constexpr std::uint32_t kNone = std::uint32_t(-1);
constexpr Timestep kUnbounded = kNever;

// Keys as in ConstraintTable: kind (2 bits) | id (30 bits).
std::uint32_t entryKey(ConstraintTable::EntryKind kind, std::uint32_t id) noexcept {
  return (std::uint32_t(kind) << 30) | id;
}

// Smaller f, fewer conflicts, closer to the goal, earlier arrival (g = f - h), later node.
struct OpenOrder {
  template <class E>
  bool operator()(const E& a, const E& b) const noexcept {
    if (a.f != b.f) return a.f > b.f;
    if (a.conflicts != b.conflicts) return a.conflicts > b.conflicts;
    if (a.distance != b.distance) return a.distance > b.distance;
    if (a.f - a.h != b.f - b.h) return a.f - a.h > b.f - b.h;
    return a.node < b.node;
  }
};

std::uint32_t saturate(std::uint64_t c) noexcept {
  return c > 0xffffffffu ? 0xffffffffu : std::uint32_t(c);
}

}  // namespace

void Sipp::indexTable(const ConstraintTable& table) {
  // Per kind|id a list of times, built in one pass (no sort of the whole table: most of its
  // entries are never looked at); a list is sorted when its vertex or edge is first needed.
  timed_head_.clear();
  links_.clear();
  permanent_.clear();
  table.forEachEntry([&](ConstraintTable::EntryKind kind, std::uint32_t id, Timestep t, bool perm) {
    const std::uint32_t k = entryKey(kind, id);
    if (perm) {
      permanent_.insert(k, std::uint32_t(t));
      return;
    }
    const auto index = std::uint32_t(links_.size());
    auto [head, added] = timed_head_.insert(k, index);
    links_.push_back(Link{t, added ? kNone : *head});
    *head = index;
  });
}

void Sipp::timedOf(std::uint32_t key, std::vector<Timestep>& out) const {
  out.clear();
  if (const std::uint32_t* head = timed_head_.find(key)) {
    for (std::uint32_t i = *head; i != kNone; i = links_[i].next) out.push_back(links_[i].t);
    std::sort(out.begin(), out.end());
  }
}

Timestep Sipp::permanentFrom(std::uint32_t key) const {
  if (permanent_.empty()) return kUnbounded;
  const std::uint32_t* from = permanent_.find(key);
  return from ? Timestep(*from) : kUnbounded;
}

Sipp::Span Sipp::intervalsOf(VertexId v) {
  auto [slot, added] = span_of_.insert(v, std::uint32_t(spans_.size()));
  if (!added) return spans_[*slot];
  using Kind = ConstraintTable::EntryKind;
  timedOf(entryKey(Kind::Vertex, v), vertex_times_);
  timedOf(entryKey(Kind::Wait, v), wait_times_);
  const Timestep* iv = vertex_times_.data();
  const Timestep* const tv_end = iv + vertex_times_.size();
  const Timestep* iw = wait_times_.data();
  const Timestep* const tw_end = iw + wait_times_.size();
  const long long pv = permanentFrom(entryKey(Kind::Vertex, v));
  const long long pw = permanentFrom(entryKey(Kind::Wait, v));
  const long long unbounded = kUnbounded;
  const auto first = std::uint32_t(intervals_.size());
  auto emit = [&](long long lo, long long hi, bool can_wait) {
    intervals_.push_back(Interval{Timestep(lo), Timestep(hi), 0, can_wait, false});
  };

  // Safe intervals: vertex entries cut times out, wait entries split between t and t + 1.
  auto time = [](const Timestep* p) { return (long long)*p; };
  long long cur = 0;
  while (cur < pv) {
    while (iv != tv_end && time(iv) < cur) ++iv;
    if (iv != tv_end && time(iv) == cur) {
      ++cur;
      continue;
    }
    if (cur >= pw) {  // no more waiting here: one interval per time, then one for all later
      if (cur >= horizon_) {
        emit(cur, unbounded, false);
        break;
      }
      emit(cur, cur, false);
      ++cur;
      continue;
    }
    while (iw != tw_end && time(iw) < cur) ++iw;
    const long long next_vertex = iv != tv_end ? time(iv) : unbounded;
    const long long next_wait = iw != tw_end ? time(iw) : unbounded;
    long long end = std::min({next_vertex - 1, next_wait, pv - 1, pw});
    if (end >= unbounded - 1) {
      emit(cur, unbounded, true);
      break;
    }
    emit(cur, end, true);
    cur = end + 1;
  }

  // Soft intervals: split where the avoidance table's counts at v change.
  if (avoid_ && first != intervals_.size()) {
    cuts_.clear();
    avoid_->forEachTimeAt(v, [&](Timestep t) {
      cuts_.push_back(t);
      cuts_.push_back(t + 1);
    });
    std::sort(cuts_.begin(), cuts_.end());
    cuts_.erase(std::unique(cuts_.begin(), cuts_.end()), cuts_.end());
    std::vector<Interval> split;
    for (std::size_t i = first; i < intervals_.size(); ++i) {
      Interval in = intervals_[i];
      if (in.can_wait) {
        auto c = std::upper_bound(cuts_.begin(), cuts_.end(), in.lo);
        for (; c != cuts_.end() && *c <= in.hi; ++c) {
          split.push_back(Interval{in.lo, *c - 1, 0, true, true});
          in.lo = *c;
        }
      }
      split.push_back(in);
    }
    intervals_.resize(first);
    for (Interval& in : split) {
      in.step_conflicts = avoid_->onWait(v, in.lo) + avoid_->atVertex(v, in.lo);
      intervals_.push_back(in);
    }
  }
  const Span span{first, std::uint32_t(intervals_.size())};
  spans_.push_back(span);
  return span;
}

Timestep Sipp::earliestDeparture(EdgeId e, Timestep from, Timestep to) {
  if (from > to) return kNever;
  if (!table_->edgeForbidden(e, from)) return from;
  const std::uint32_t key = entryKey(ConstraintTable::EntryKind::Edge, e);
  const Timestep perm = permanentFrom(key);
  timedOf(key, edge_times_);
  auto it = std::lower_bound(edge_times_.begin(), edge_times_.end(), from);
  Timestep t = from;
  while (t < perm && it != edge_times_.end() && *it == t) {
    ++t;
    ++it;
  }
  return t < perm && t <= to ? t : kNever;
}

LowLevelResult Sipp::search(const Roadmap& roadmap, VertexId start, const DistanceTable& distances,
                            const ConstraintTable& table, const Termination& termination,
                            const ConflictAvoidanceTable* avoid) {
  LowLevelResult result;
  const VertexId goal = distances.goal();
  const Timestep goal_free = table.goalFreeFrom();
  if (!distances.reachable(start) || goal_free == kNever) return result;
  if (table.vertexForbidden(start, 0)) return result;
  if (avoid && avoid->empty()) avoid = nullptr;
  table_ = &table;
  avoid_ = avoid;
  horizon_ = std::max(table.lastTime(), avoid ? avoid->lastTime() : -1) + 1;
  indexTable(table);
  span_of_.clear();
  spans_.clear();
  intervals_.clear();
  best_.clear();
  nodes_.clear();
  closed_.clear();
  open_.clear();

  auto push = [&](VertexId v, EdgeId edge, Timestep t, std::uint32_t interval, std::uint32_t parent,
                  std::uint32_t conflicts) {
    if (interval >= best_.size()) best_.resize(intervals_.size(), kNone);
    std::uint32_t& slot = best_[interval];
    if (slot != kNone) {
      // Keep the earlier arrival (it dominates), then the fewer conflicts; an earlier arrival
      // reopens an expanded state.
      const Node& old = nodes_[slot];
      if (old.time < t || (old.time == t && (closed_[slot] || old.conflicts <= conflicts))) return;
    }
    const auto id = std::uint32_t(nodes_.size());
    slot = id;
    nodes_.push_back(Node{v, edge, t, interval, parent, conflicts});
    closed_.push_back(0);
    const Timestep h = std::max(distances[v], goal_free - t);
    open_.push_back(OpenEntry{t + h, conflicts, distances[v], h, id});
    std::push_heap(open_.begin(), open_.end(), OpenOrder{});
    ++result.generated;
  };

  push(start, kNoEdge, 0, intervalsOf(start).begin, kNone, 0);
  while (!open_.empty()) {
    std::pop_heap(open_.begin(), open_.end(), OpenOrder{});
    const OpenEntry top = open_.back();
    open_.pop_back();
    const Node node = nodes_[top.node];
    if (best_[node.interval] != top.node) continue;  // superseded
    closed_[top.node] = 1;
    ++result.expanded;
    if ((result.expanded & 255) == 0 && termination.check() != StopReason::None) {
      result.status = LowLevelStatus::Stopped;
      return result;
    }
    if (params_.max_expansions != 0 && result.expanded > params_.max_expansions) {
      result.status = LowLevelStatus::ExpansionLimit;
      return result;
    }
    const VertexId v = node.vertex;
    const Timestep t0 = node.time;
    if (v == goal && t0 >= goal_free) {
      std::vector<std::uint32_t> chain;
      for (std::uint32_t i = top.node; i != kNone; i = nodes_[i].parent) chain.push_back(i);
      std::reverse(chain.begin(), chain.end());
      result.path.push_back(PathStep{start, 0});
      for (std::size_t k = 1; k < chain.size(); ++k) {
        const Node& from = nodes_[chain[k - 1]];
        const Node& to = nodes_[chain[k]];
        const Timestep leave = to.edge == kNoEdge ? to.time : to.time - roadmap.duration(to.edge);
        for (Timestep s = from.time + 1; s <= leave; ++s) result.path.push_back({from.vertex, s});
        if (to.edge != kNoEdge) result.path.push_back({to.vertex, to.time});
      }
      trimTrailingWaits(result.path);
      result.status = LowLevelStatus::Found;
      return result;
    }
    const Interval in = intervals_[node.interval];
    const Timestep leave_by = in.can_wait ? in.hi : t0;
    const std::uint64_t c0 = node.conflicts;
    if (in.joins_next) {
      const std::uint64_t c = avoid ? c0 + std::uint64_t(in.hi - t0) * in.step_conflicts +
                                          avoid->onWait(v, in.hi) + avoid->atVertex(v, in.hi + 1)
                                    : 0;
      push(v, kNoEdge, in.hi + 1, node.interval + 1, top.node, saturate(c));
    }
    for (EdgeId e = roadmap.edgesBegin(v); e < roadmap.edgesEnd(v); ++e) {
      const VertexId u = roadmap.target(e);
      if (!distances.reachable(u)) continue;
      const Timestep d = roadmap.duration(e);
      const Span span = intervalsOf(u);
      const Timestep first_arrival = t0 + d;
      const Timestep last_arrival = leave_by == kUnbounded ? kUnbounded : leave_by + d;
      // The first interval of u that ends at or after the first possible arrival.
      std::uint32_t j = std::uint32_t(
          std::partition_point(intervals_.begin() + span.begin, intervals_.begin() + span.end,
                               [&](const Interval& x) { return x.hi < first_arrival; }) -
          intervals_.begin());
      for (; j < span.end && intervals_[j].lo <= last_arrival; ++j) {
        const Interval& to = intervals_[j];
        const Timestep from = std::max(t0, to.lo - d);
        const Timestep until = std::min(leave_by, to.hi == kUnbounded ? kUnbounded : to.hi - d);
        const Timestep t = earliestDeparture(e, from, until);
        if (t == kNever) continue;
        const std::uint64_t c = avoid ? c0 + std::uint64_t(t - t0) * in.step_conflicts +
                                            avoid->onEdge(e, t) + avoid->atVertex(u, t + d)
                                      : 0;
        push(u, e, t + d, j, top.node, saturate(c));
      }
    }
  }
  return result;
}

}  // namespace mrmp
