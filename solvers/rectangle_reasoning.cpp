#include "mrmp/solvers/rectangle_reasoning.hpp"

#include <algorithm>
#include <cstdlib>

namespace mrmp::detail {

namespace {

struct Point {
  std::int32_t x, y;
};

int sign(std::int32_t d) { return d > 0 ? 1 : d < 0 ? -1 : 0; }

// The last time up to which `path` is at every step at its lattice distance from its start
// (unit edges: step t of the path is its vertex at time t).
Timestep manhattanPrefix(const Roadmap& r, const Path& path) {
  const Point s{r.latticeX(path[0].vertex), r.latticeY(path[0].vertex)};
  Timestep end = 0;
  while (end + 1 < Timestep(path.size())) {
    const VertexId v = path[std::size_t(end) + 1].vertex;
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
  const Path* path[2] = {&solution[agent[0]], &solution[agent[1]]};
  // Candidate corner times on each prefix, and whether the MDD has only that vertex then.
  std::vector<std::pair<Timestep, bool>> times[2];
  for (int i = 0; i < 2; ++i) {
    const Timestep prefix = manhattanPrefix(r, *path[i]);
    if (prefix < t) return std::nullopt;  // the conflict is past a Manhattan prefix
    const bool have_mdd = mdd[i] && !mdd[i]->empty();
    for (Timestep u = t; u <= prefix; ++u) {
      const bool single =
          have_mdd && mdd[i]->onlyPlace(vertexPlace((*path[i])[std::size_t(u)].vertex), false, u);
      if (u == t || u == prefix || single) times[i].emplace_back(u, single);
    }
  }
  auto point = [&](VertexId v) { return Point{r.latticeX(v), r.latticeY(v)}; };
  const Point start[2] = {point((*path[0])[0].vertex), point((*path[1])[0].vertex)};

  std::optional<Rectangle> best;
  for (const auto& [ta, single_a] : times[0]) {
    for (const auto& [tb, single_b] : times[1]) {
      const bool single[2] = {single_a, single_b};
      const Point goal[2] = {point((*path[0])[std::size_t(ta)].vertex),
                             point((*path[1])[std::size_t(tb)].vertex)};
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
      const int cardinal = int(g[v].x == rg.x && single[v]) + int(g[h].y == rg.y && single[h]);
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
          const Path& route = *path[i];
          breaks |=
              (when < Timestep(route.size()) ? route[std::size_t(when)] : route.back()).vertex == w;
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
