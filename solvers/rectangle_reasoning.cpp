#include "mrmp/solvers/rectangle_reasoning.hpp"

#include <algorithm>
#include <cstdlib>

namespace mrmp::detail {

namespace {

struct Point {
  std::int32_t x, y;
};

int sign(std::int32_t d) { return d > 0 ? 1 : d < 0 ? -1 : 0; }

// The vertex of `path` at every integer time 0..size-1 (unit edges: one step per timestep), and
// the last time up to which the path is at every step at its lattice distance from its start.
Timestep manhattanPrefix(const Roadmap& r, const Path& path, std::vector<VertexId>& at) {
  at.clear();
  for (const PathStep& s : path) at.push_back(s.vertex);
  const Point s{r.latticeX(at[0]), r.latticeY(at[0])};
  Timestep end = 0;
  while (end + 1 < Timestep(at.size())) {
    const VertexId v = at[std::size_t(end) + 1];
    if (std::abs(r.latticeX(v) - s.x) + std::abs(r.latticeY(v) - s.y) != end + 1) break;
    ++end;
  }
  return end;
}

}  // namespace

RectangleReasoner::RectangleReasoner(const Instance& instance, const ConflictChecker& conflicts)
    : instance_(instance), conflicts_(conflicts) {}

bool RectangleReasoner::unitLattice(const Roadmap& r) {
  auto [it, added] = unit_lattice_.try_emplace(&r, false);
  if (!added) return it->second;
  bool ok = r.lattice().has_value() && r.unitDurations();
  for (EdgeId e = 0; ok && e < EdgeId(r.numEdges()); ++e) {
    const VertexId u = r.source(e), v = r.target(e);
    ok = std::abs(r.latticeX(u) - r.latticeX(v)) + std::abs(r.latticeY(u) - r.latticeY(v)) == 1;
  }
  return it->second = ok;
}

bool RectangleReasoner::collideAt(AgentId a, AgentId b, VertexId v) {
  auto& known = collide_[{conflicts_.robotType(a), conflicts_.robotType(b)}];
  if (known.empty()) known.assign(instance_.roadmap(a).numVertices(), -1);
  if (known[v] < 0) {
    scratch_.clear();
    conflicts_.conflictingStates(a, vertexPlace(v), b, scratch_);
    known[v] = std::find(scratch_.begin(), scratch_.end(), vertexPlace(v)) != scratch_.end();
  }
  return known[v] == 1;
}

std::optional<RectangleReasoner::Rectangle> RectangleReasoner::find(const Conflict& conflict,
                                                                    const Solution& solution,
                                                                    const Mdd* mdd_a,
                                                                    const Mdd* mdd_b) {
  const AgentId agent[2] = {conflict.a, conflict.b};
  const Roadmap& r = instance_.roadmap(agent[0]);
  if (&instance_.roadmap(agent[1]) != &r || !unitLattice(r)) return std::nullopt;
  const Mdd* mdd[2] = {mdd_a, mdd_b};
  const Timestep t = std::max<Timestep>(conflict.t, 0);
  Timestep prefix[2];
  std::vector<Timestep> times[2];
  for (int i = 0; i < 2; ++i) {
    prefix[i] = manhattanPrefix(r, solution[agent[i]], positions_[i]);
    if (prefix[i] < t) return std::nullopt;  // the conflict is past a Manhattan prefix
    times[i].push_back(t);
    if (mdd[i] && !mdd[i]->empty()) {
      for (Timestep u = t + 1; u < prefix[i]; ++u) {
        if (mdd[i]->onlyPlace(vertexPlace(positions_[i][std::size_t(u)]), false, u)) {
          times[i].push_back(u);
        }
      }
    }
    if (prefix[i] > t) times[i].push_back(prefix[i]);
  }
  auto point = [&](VertexId v) { return Point{r.latticeX(v), r.latticeY(v)}; };
  const Point start[2] = {point(positions_[0][0]), point(positions_[1][0])};

  std::optional<Rectangle> best;
  for (const Timestep ta : times[0]) {
    for (const Timestep tb : times[1]) {
      const Timestep at[2] = {ta, tb};
      const Point goal[2] = {point(positions_[0][std::size_t(ta)]),
                             point(positions_[1][std::size_t(tb)])};
      // Axis directions in which both prefixes move (or stay).
      int dx[2];
      bool opposite = false;
      for (int axis = 0; axis < 2; ++axis) {
        const int d0 = sign(axis == 0 ? goal[0].x - start[0].x : goal[0].y - start[0].y);
        const int d1 = sign(axis == 0 ? goal[1].x - start[1].x : goal[1].y - start[1].y);
        opposite |= d0 * d1 < 0;
        dx[axis] = d0 != 0 ? d0 : d1 != 0 ? d1 : 1;
      }
      if (opposite) continue;
      auto flip = [&](Point p) { return Point{dx[0] * p.x, dx[1] * p.y}; };
      const Point s[2] = {flip(start[0]), flip(start[1])}, g[2] = {flip(goal[0]), flip(goal[1])};
      if (s[0].x + s[0].y != s[1].x + s[1].y || s[0].x == s[1].x) continue;
      const int v = s[0].x > s[1].x ? 0 : 1, h = 1 - v;  // v crosses rows, h columns
      const Point rs{s[v].x, s[h].y};
      const Point rg{std::min(g[0].x, g[1].x), std::min(g[0].y, g[1].y)};
      if (rg.x < rs.x || rg.y < rs.y) continue;
      // Cardinal branches: the agent's prefix point is in every MDD path and the barrier spans
      // every place where such a path can cross it.
      auto singleton = [&](int i) {
        return mdd[i] && !mdd[i]->empty() &&
               mdd[i]->onlyPlace(vertexPlace(positions_[i][std::size_t(at[i])]), false, at[i]);
      };
      const int cardinal =
          int(g[v].x == rg.x && singleton(v)) + int(g[h].y == rg.y && singleton(h));
      const long long area = (long long)(rg.x - rs.x + 1) * (rg.y - rs.y + 1);
      if (best &&
          (cardinal < best->cardinal || (cardinal == best->cardinal && area <= best->area))) {
        continue;
      }
      // The barriers: v's along the far row, h's along the far column, each point at its
      // distance from the agent's start; both current paths must break theirs.
      Constraint barrier[2];
      bool blocked = true;
      for (int i = 0; i < 2 && blocked; ++i) {
        const bool row = i == v;
        const std::int32_t length = row ? rg.x - rs.x : rg.y - rs.y;
        VertexId first = kNoVertex, last = kNoVertex;
        Timestep last_time = 0;
        bool breaks = false;
        for (std::int32_t k = 0; k <= length; ++k) {
          const Point p = row ? Point{rs.x + k, rg.y} : Point{rg.x, rs.y + k};
          const VertexId w = r.latticeVertex(dx[0] * p.x, dx[1] * p.y);
          if (w == kNoVertex) continue;
          const Timestep when = std::abs(p.x - s[i].x) + std::abs(p.y - s[i].y);
          if (first == kNoVertex) first = w;
          last = w;
          last_time = when;
          const auto& pos = positions_[i];
          breaks |= when < Timestep(pos.size()) ? pos[std::size_t(when)] == w : pos.back() == w;
        }
        blocked = breaks;
        barrier[i] = Constraint{agent[i], ConstraintKind::Barrier, first, last, last_time};
      }
      if (!blocked) continue;
      // The conflict model must make a meeting anywhere in the rectangle a collision.
      bool collide = true;
      for (std::int32_t x = rs.x; collide && x <= rg.x; ++x) {
        for (std::int32_t y = rs.y; collide && y <= rg.y; ++y) {
          const VertexId w = r.latticeVertex(dx[0] * x, dx[1] * y);
          collide = w == kNoVertex || collideAt(agent[0], agent[1], w);
        }
      }
      if (!collide) continue;
      best = Rectangle{{barrier[0], barrier[1]}, cardinal, area};
    }
  }
  return best;
}

}  // namespace mrmp::detail
