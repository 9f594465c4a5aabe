#include "mrmp/solvers/space_time_astar.hpp"

#include <algorithm>

namespace mrmp {
namespace {

// Open list order: smaller f, then fewer conflicts, then smaller h (deeper), then the later node
// (depth-first among equals), so ties are broken the same way on every run.
struct OpenOrder {
  template <class E>
  bool operator()(const E& a, const E& b) const noexcept {
    if (a.f != b.f) return a.f > b.f;
    if (a.conflicts != b.conflicts) return a.conflicts > b.conflicts;
    if (a.h != b.h) return a.h > b.h;
    return a.node < b.node;
  }
};

}  // namespace

LowLevelResult SpaceTimeAStar::search(const Roadmap& roadmap, VertexId start,
                                      const DistanceTable& distances, const ConstraintTable& table,
                                      const Termination& termination,
                                      const ConflictAvoidanceTable* avoid) {
  LowLevelResult result;
  const VertexId goal = distances.goal();
  const Timestep goal_free = table.goalFreeFrom();
  if (!distances.reachable(start) || goal_free == kNever) return result;
  if (table.vertexForbidden(start, 0)) return result;
  if (avoid && avoid->empty()) avoid = nullptr;
  const Timestep merge_time = std::max(table.lastTime(), avoid ? avoid->lastTime() : -1) + 1;

  nodes_.clear();
  open_.clear();
  seen_.clear();
  // With a length constraint, a state at the goal reached by waiting there is not a goal (the
  // arrival is the start of the wait), so it is kept apart from the goal reached by a move.
  const bool length = table.earliestArrival() > 0;
  auto key = [&](VertexId v, Timestep t, bool waited = false) {
    const std::uint64_t held = length && waited && v == goal ? std::uint64_t(1) << 63 : 0;
    return held | (std::uint64_t(v) << 32) | std::uint32_t(std::min(t, merge_time));
  };
  auto waited = [&](const Node& n) {
    return length && n.parent != std::uint32_t(-1) && nodes_[n.parent].vertex == n.vertex;
  };
  auto heuristic = [&](VertexId v, Timestep t) { return std::max(distances[v], goal_free - t); };
  auto push = [&](VertexId v, Timestep t, std::uint32_t parent, std::uint32_t conflicts) {
    const auto id = static_cast<std::uint32_t>(nodes_.size());
    auto [slot, added] = seen_.insert(
        key(v, t, length && parent != std::uint32_t(-1) && nodes_[parent].vertex == v), id);
    if (!added) {
      // Seen before: keep the earlier arrival (merged states), then the fewer conflicts.
      const Node& old = nodes_[*slot];
      if (closed_[*slot] || old.time < t || (old.time == t && old.conflicts <= conflicts)) return;
      *slot = id;
    }
    nodes_.push_back(Node{v, t, parent, conflicts});
    closed_.push_back(0);
    const Timestep h = heuristic(v, t);
    open_.push_back(OpenEntry{t + h, conflicts, h, id});
    std::push_heap(open_.begin(), open_.end(), OpenOrder{});
    ++result.generated;
  };

  closed_.clear();
  push(start, 0, std::uint32_t(-1), 0);
  while (!open_.empty()) {
    std::pop_heap(open_.begin(), open_.end(), OpenOrder{});
    const OpenEntry top = open_.back();
    open_.pop_back();
    const Node node = nodes_[top.node];
    if (*seen_.find(key(node.vertex, node.time, waited(node))) != top.node) continue;  // superseded
    closed_[top.node] = 1;
    ++result.expanded;
    if ((result.expanded & 1023) == 0 && termination.check() != StopReason::None) {
      result.status = LowLevelStatus::Stopped;
      return result;
    }
    if (params_.max_expansions != 0 && result.expanded > params_.max_expansions) {
      result.status = LowLevelStatus::ExpansionLimit;
      return result;
    }
    if (node.vertex == goal && node.time >= goal_free && !waited(node)) {
      for (std::uint32_t i = top.node; i != std::uint32_t(-1); i = nodes_[i].parent) {
        result.path.push_back(PathStep{nodes_[i].vertex, nodes_[i].time});
      }
      std::reverse(result.path.begin(), result.path.end());
      trimTrailingWaits(result.path);
      result.status = LowLevelStatus::Found;
      return result;
    }
    const VertexId v = node.vertex;
    const Timestep t = node.time;
    const std::uint32_t c = node.conflicts;
    if (!table.waitForbidden(v, t) && !table.vertexForbidden(v, t + 1)) {
      push(v, t + 1, top.node, avoid ? c + avoid->atVertex(v, t + 1) + avoid->onWait(v, t) : 0);
    }
    for (EdgeId e = roadmap.edgesBegin(v); e < roadmap.edgesEnd(v); ++e) {
      const VertexId u = roadmap.target(e);
      const Timestep arrive = t + roadmap.duration(e);
      if (!distances.reachable(u) || table.edgeForbidden(e, t) ||
          table.vertexForbidden(u, arrive)) {
        continue;
      }
      push(u, arrive, top.node, avoid ? c + avoid->atVertex(u, arrive) + avoid->onEdge(e, t) : 0);
    }
  }
  return result;
}

}  // namespace mrmp

namespace mrmp {

LowLevelKind resolveLowLevel(LowLevelKind kind, const Roadmap& roadmap) noexcept {
  if (kind != LowLevelKind::Auto) return kind;
  const auto& lattice = roadmap.lattice();
  return lattice && lattice->spacing >= 1.0 ? LowLevelKind::AStar : LowLevelKind::Sipp;
}

}  // namespace mrmp
