#include "mrmp/solvers/constraint_table.hpp"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

namespace mrmp {

void ConstraintTable::reset(VertexId goal) {
  goal_ = goal;
  last_time_ = -1;
  goal_last_ = -1;
  earliest_arrival_ = 0;
  goal_blocked_ = false;
  permanent_.clear();
  timed_.clear();
  required_.clear();
}

void ConstraintTable::requireVertex(VertexId v, Timestep t) {
  if (t < 0) return;
  auto it = std::lower_bound(required_.begin(), required_.end(), std::make_pair(t, VertexId(0)));
  if (it != required_.end() && it->first == t) {
    if (it->second != v) it->second = kNoVertex;  // two different places at once: none
  } else {
    required_.insert(it, {t, v});
  }
  last_time_ = std::max(last_time_, t);
  if (goal_ != kNoVertex && v != goal_) goal_last_ = std::max(goal_last_, t);
}

bool ConstraintTable::requirementForbids(VertexId v, Timestep t) const noexcept {
  auto it = std::lower_bound(required_.begin(), required_.end(), std::make_pair(t, VertexId(0)));
  return it != required_.end() && it->first == t && it->second != v;
}

void ConstraintTable::insert(std::uint32_t kind, std::uint32_t id, Timestep t, bool permanent) {
  if (id >= (1u << 30)) throw std::length_error("ConstraintTable: id above 2^30");
  if (t < 0) {
    if (!permanent) return;
    t = 0;
  }
  const std::uint32_t k = key(kind, id);
  if (permanent) {
    auto [value, added] = permanent_.insert(k, std::uint32_t(t));
    if (!added && Timestep(*value) > t) *value = std::uint32_t(t);
  } else {
    timed_.insert(timedKey(k, t), 0);
  }
  last_time_ = std::max(last_time_, t);
  if (kind != kEdge && id == goal_) {
    if (permanent) goal_blocked_ = true;
    goal_last_ = std::max(goal_last_, t);
  }
}

void ConstraintTable::forbidVertex(VertexId v, Timestep t) { insert(kVertex, v, t, false); }
void ConstraintTable::forbidEdge(EdgeId e, Timestep t) { insert(kEdge, e, t, false); }
void ConstraintTable::forbidWait(VertexId v, Timestep t) { insert(kWait, v, t, false); }
void ConstraintTable::forbidVertexFrom(VertexId v, Timestep t) { insert(kVertex, v, t, true); }
void ConstraintTable::forbidEdgeFrom(EdgeId e, Timestep t) { insert(kEdge, e, t, true); }
void ConstraintTable::forbidWaitFrom(VertexId v, Timestep t) { insert(kWait, v, t, true); }

void ConstraintTable::requireArrivalAfter(Timestep t) {
  if (t < 0) return;
  earliest_arrival_ = std::max(earliest_arrival_, t + 1);
  last_time_ = std::max(last_time_, t);
}

void ConstraintTable::addBarrier(const Constraint& c, const Roadmap& roadmap) {
  if (!roadmap.lattice()) throw std::invalid_argument("ConstraintTable: a barrier off a lattice");
  const std::int32_t x0 = roadmap.latticeX(c.from), y0 = roadmap.latticeY(c.from);
  const std::int32_t x1 = roadmap.latticeX(c.to), y1 = roadmap.latticeY(c.to);
  if (x0 != x1 && y0 != y1) {
    throw std::invalid_argument("ConstraintTable: a barrier not along a lattice row or column");
  }
  const std::int32_t dx = x1 > x0 ? 1 : x1 < x0 ? -1 : 0, dy = y1 > y0 ? 1 : y1 < y0 ? -1 : 0;
  const std::int32_t steps = std::abs(x1 - x0) + std::abs(y1 - y0);
  for (std::int32_t k = 0; k <= steps; ++k) {
    const VertexId v = roadmap.latticeVertex(x1 - k * dx, y1 - k * dy);
    if (v != kNoVertex) forbidVertex(v, c.t - k);
  }
}

void ConstraintTable::add(const Constraint& c, const Roadmap& roadmap) {
  if (c.kind == ConstraintKind::Vertex) {
    forbidVertex(c.from, c.t);
  } else if (c.kind == ConstraintKind::Positive) {
    requireVertex(c.from, c.t);
    if (c.to != kNoVertex) requireVertex(c.to, c.t + 1);
  } else if (c.kind == ConstraintKind::Range) {
    for (Timestep t = 0; t <= c.t; ++t) forbidVertex(c.from, t);
  } else if (c.kind == ConstraintKind::Length) {
    requireArrivalAfter(c.t);
  } else if (c.kind == ConstraintKind::Barrier) {
    addBarrier(c, roadmap);
  } else if (c.kind == ConstraintKind::AvoidResting) {
    throw std::invalid_argument("ConstraintTable: an avoid-resting constraint needs the conflicts");
  } else if (c.from == c.to) {
    forbidWait(c.from, c.t);
  } else {
    const EdgeId e = roadmap.findEdge(c.from, c.to);
    if (e == kNoEdge) throw std::invalid_argument("ConstraintTable: constraint on a non-edge");
    forbidEdge(e, c.t);
  }
}

}  // namespace mrmp
