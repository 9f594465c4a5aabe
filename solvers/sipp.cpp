#include "mrmp/solvers/sipp.hpp"

#include <algorithm>

namespace mrmp {
namespace {

constexpr std::uint32_t kNone = std::uint32_t(-1);
constexpr Timestep kUnbounded = kNever;

// Smaller f, fewer conflicts, then the earliest time the goal could be reached ignoring the
// table (arrival + distance), closer to the goal, earlier arrival, later node.
struct OpenOrder {
  template <class E>
  bool operator()(const E& a, const E& b) const noexcept {
    if (a.f != b.f) return a.f > b.f;
    if (a.conflicts != b.conflicts) return a.conflicts > b.conflicts;
    if (a.time + a.distance != b.time + b.distance) {
      return a.time + a.distance > b.time + b.distance;
    }
    if (a.distance != b.distance) return a.distance > b.distance;
    if (a.time != b.time) return a.time > b.time;
    return a.node < b.node;
  }
};

std::uint32_t saturate(std::uint64_t c) noexcept {
  return c > 0xffffffffu ? 0xffffffffu : std::uint32_t(c);
}

}  // namespace

void Sipp::indexTable(const Roadmap& roadmap, const ConstraintTable& table) {
  // Per kind and id a list of times, built in one pass (no sort of the whole table: most of its
  // entries are never looked at); a list is sorted when its vertex or edge is first needed.
  const std::size_t sizes[3] = {roadmap.numVertices(), roadmap.numEdges(), roadmap.numVertices()};
  for (int k = 0; k < 3; ++k) {
    for (std::uint32_t id : touched_[k]) entries_[k][id] = Entries{};
    touched_[k].clear();
  }
  links_.clear();
  sorted_.clear();
  table.forEachEntry([&](ConstraintTable::EntryKind kind, std::uint32_t id, Timestep t, bool perm) {
    const int k = int(kind);
    if (id >= sizes[k]) return;  // not on this roadmap: never asked
    if (entries_[k].size() < sizes[k]) entries_[k].resize(sizes[k]);  // first entry of kind k
    Entries& e = entries_[k][id];
    if (e.head == kNone && e.permanent == kUnbounded) touched_[k].push_back(id);
    if (perm) {
      e.permanent = std::min(e.permanent, t);
      return;
    }
    links_.push_back(Link{t, e.head});
    e.head = std::uint32_t(links_.size() - 1);
  });
}

void Sipp::sortedTimes(Entries& e) {
  if (e.sorted_begin != kNone || e.head == kNone) return;  // sorted, or none (never cached)
  e.sorted_begin = std::uint32_t(sorted_.size());
  for (std::uint32_t i = e.head; i != kNone; i = links_[i].next) sorted_.push_back(links_[i].t);
  e.sorted_end = std::uint32_t(sorted_.size());
  std::sort(sorted_.begin() + e.sorted_begin, sorted_.end());
}

Sipp::Span Sipp::intervalsOf(VertexId v) {
  std::uint32_t& slot = span_of_[v];
  if (slot != kNone) return spans_[slot];
  slot = std::uint32_t(spans_.size());
  using Kind = ConstraintTable::EntryKind;
  Entries& ev = entriesOf(int(Kind::Vertex), v);
  Entries& ew = entriesOf(int(Kind::Wait), v);
  sortedTimes(ev);
  sortedTimes(ew);
  const Timestep* iv = sortedBegin(ev);
  const Timestep* const tv_end = sortedEnd(ev);
  const Timestep* iw = sortedBegin(ew);
  const Timestep* const tw_end = sortedEnd(ew);
  const long long pv = ev.permanent;
  const long long pw = ew.permanent;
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
    std::vector<Interval>& split = split_;
    split.clear();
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
  span_vertex_.push_back(v);
  return span;
}

Timestep Sipp::earliestDeparture(EdgeId e, Timestep from, Timestep to) {
  if (from > to) return kNever;
  constexpr int kEdge = int(ConstraintTable::EntryKind::Edge);
  if (touched_[kEdge].empty()) return from;  // no edge entries (and no cache misses for them)
  Entries& entries = entries_[kEdge][e];
  if (from >= entries.permanent) return kNever;
  if (entries.head == kNone) return from;
  sortedTimes(entries);
  const Timestep* const end = sortedEnd(entries);
  const Timestep* it = std::lower_bound(sortedBegin(entries), end, from);
  Timestep t = from;
  while (t < entries.permanent && it != end && *it == t) {
    ++t;
    ++it;
  }
  return t < entries.permanent && t <= to ? t : kNever;
}

LowLevelResult Sipp::search(const Roadmap& roadmap, VertexId start, const DistanceTable& distances,
                            const ConstraintTable& table, const Termination& termination,
                            const ConflictAvoidanceTable* avoid) {
  LowLevelResult result;
  const VertexId goal = distances.goal();
  const Timestep goal_free = table.goalFreeFrom();
  if (!distances.reachable(start) || goal_free == kNever) return result;
  if (table.vertexForbidden(start, 0)) return result;
  if (table.earliestArrival() > 0 || table.hasRequirements()) {
    return length_astar_.search(roadmap, start, distances, table, termination, avoid);
  }
  if (avoid && avoid->empty()) avoid = nullptr;
  table_ = &table;
  avoid_ = avoid;
  horizon_ = std::max(table.lastTime(), avoid ? avoid->lastTime() : -1) + 1;
  indexTable(roadmap, table);
  if (span_of_.size() < roadmap.numVertices()) span_of_.resize(roadmap.numVertices(), kNone);
  for (VertexId v : span_vertex_) span_of_[v] = kNone;
  span_vertex_.clear();
  spans_.clear();
  intervals_.clear();
  best_.clear();
  nodes_.clear();
  closed_.clear();
  open_.clear();

  // The goal rule at generation: a goal state whose cost is the f of the state being expanded,
  // with no more conflicts than it, is what the search would return (no open state leads to a
  // cheaper path, or to one as cheap with fewer conflicts: f and conflicts never decrease along
  // a path), so the search stops there instead of expanding the rest of the plateau first.
  std::uint32_t early_goal = kNone;
  Timestep expanding_f = -1;
  std::uint32_t expanding_conflicts = 0;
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
    if (v == goal && t >= goal_free && t + h == expanding_f && conflicts <= expanding_conflicts) {
      early_goal = id;
    }
    open_.push_back(OpenEntry{t + h, conflicts, distances[v], t, id});
    std::push_heap(open_.begin(), open_.end(), OpenOrder{});
    ++result.generated;
  };

  auto finish = [&](std::uint32_t last) {
    chain_.clear();
    for (std::uint32_t i = last; i != kNone; i = nodes_[i].parent) chain_.push_back(i);
    std::reverse(chain_.begin(), chain_.end());
    result.path.push_back(PathStep{start, 0});
    for (std::size_t k = 1; k < chain_.size(); ++k) {
      const Node& from = nodes_[chain_[k - 1]];
      const Node& to = nodes_[chain_[k]];
      const Timestep leave = to.edge == kNoEdge ? to.time : to.time - roadmap.duration(to.edge);
      for (Timestep s = from.time + 1; s <= leave; ++s) result.path.push_back({from.vertex, s});
      if (to.edge != kNoEdge) result.path.push_back({to.vertex, to.time});
    }
    trimTrailingWaits(result.path);
    result.status = LowLevelStatus::Found;
    return result;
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
    expanding_f = top.f;
    expanding_conflicts = top.conflicts;
    if (v == goal && t0 >= goal_free) return finish(top.node);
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
    if (early_goal != kNone) return finish(early_goal);
  }
  return result;
}

}  // namespace mrmp
