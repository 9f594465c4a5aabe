// MDDs against a brute-force enumeration of every optimal path on tiny roadmaps, with random
// constraints and edges of several timesteps.

#include "mrmp/solvers/mdd.hpp"

#include <gtest/gtest.h>

#include <random>
#include <set>
#include <tuple>

namespace mrmp {
namespace {

using PlaceKey = std::tuple<VertexId, EdgeId, Timestep>;

PlaceKey keyOf(const Place& p) { return {p.atVertex() ? p.vertex : kNoVertex, p.edge, p.step}; }

// Every path's places per level, by depth-first enumeration.
struct Levels {
  std::vector<std::set<PlaceKey>> states, motions;
  std::set<std::pair<VertexId, Timestep>> vertices;  // (vertex, time) of the paths' steps
  int paths = 0;
};

void enumerate(const Roadmap& r, const ConstraintTable& table, VertexId goal, Timestep cost,
               std::vector<std::pair<Place, Place>>& trail,
               std::vector<std::pair<VertexId, Timestep>>& steps, VertexId v, Timestep t,
               Levels& out) {
  if (t == cost) {
    if (v != goal) return;
    ++out.paths;
    for (Timestep k = 0; k < cost; ++k) {
      out.states[k].insert(keyOf(trail[k].first));
      out.motions[k].insert(keyOf(trail[k].second));
    }
    for (const auto& s : steps) out.vertices.insert(s);
    out.vertices.insert({v, t});
    return;
  }
  steps.push_back({v, t});
  if (!table.waitForbidden(v, t) && !table.vertexForbidden(v, t + 1)) {
    trail.push_back({vertexPlace(v), vertexPlace(v)});
    enumerate(r, table, goal, cost, trail, steps, v, t + 1, out);
    trail.pop_back();
  }
  for (EdgeId e = r.edgesBegin(v); e < r.edgesEnd(v); ++e) {
    const Timestep d = r.duration(e);
    const VertexId u = r.target(e);
    if (t + d > cost || table.edgeForbidden(e, t) || table.vertexForbidden(u, t + d)) continue;
    for (Timestep s = 0; s < d; ++s) {
      trail.push_back({s == 0 ? vertexPlace(v) : Place{v, e, s}, Place{v, e, s}});
    }
    enumerate(r, table, goal, cost, trail, steps, u, t + d, out);
    trail.resize(trail.size() - std::size_t(d));
  }
  steps.pop_back();
}

// The optimal cost by enumeration (-1: none up to `horizon`) and its levels.
Timestep optimum(const Roadmap& r, const ConstraintTable& table, VertexId start, VertexId goal,
                 Timestep horizon, Levels& levels) {
  if (table.vertexForbidden(start, 0)) return -1;
  for (Timestep c = std::max<Timestep>(0, table.goalFreeFrom()); c <= horizon; ++c) {
    if (table.goalFreeFrom() > c) continue;
    levels = Levels{};
    levels.states.resize(std::size_t(c));
    levels.motions.resize(std::size_t(c));
    std::vector<std::pair<Place, Place>> trail;
    std::vector<std::pair<VertexId, Timestep>> steps;
    enumerate(r, table, goal, c, trail, steps, start, 0, levels);
    if (levels.paths > 0) return c;
  }
  return -1;
}

// A 3x3 grid (unit edges) plus, when `long_edges`, two edges of 2 and 3 timesteps.
Roadmap tinyRoadmap(bool long_edges) {
  RoadmapBuilder b(ConfigSpace::R2);
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 3; ++x) {
      const double c[2] = {double(x), double(y)};
      b.addVertex(c);
    }
  }
  for (VertexId v = 0; v < 9; ++v) {
    if (v % 3 < 2) b.addEdge(v, v + 1);
    if (v < 6) b.addEdge(v, v + 3);
  }
  if (long_edges) {
    b.addEdge(0, 8, 3);
    b.addEdge(2, 6, 2);
  }
  return std::move(b).build();
}

TEST(Mdd, LevelsMatchEveryOptimalPath) {
  std::mt19937_64 rng(7);
  int compared = 0, singles = 0, multi = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Roadmap r = tinyRoadmap(trial % 2 == 1);
    const auto start = VertexId(rng() % 9), goal = VertexId(rng() % 9);
    ConstraintTable table(goal);
    const int constraints = int(rng() % 7);
    for (int k = 0; k < constraints; ++k) {
      const auto t = Timestep(rng() % 6);
      const auto v = VertexId(rng() % 9);
      switch (rng() % 3) {
        case 0:
          table.forbidVertex(v, t);
          break;
        case 1:
          table.forbidWait(v, t);
          break;
        default:
          table.forbidEdge(EdgeId(rng() % r.numEdges()), t);
      }
    }
    Levels levels;
    const Timestep cost = optimum(r, table, start, goal, 10, levels);
    if (cost < 0) continue;
    SCOPED_TRACE("trial " + std::to_string(trial));
    const DistanceTable d(r, goal);
    const Mdd mdd(r, start, d, table, cost);
    ASSERT_FALSE(mdd.empty());
    EXPECT_EQ(mdd.cost(), cost);
    std::set<std::pair<VertexId, Timestep>> nodes;
    for (const Mdd::Node& n : mdd.nodes()) nodes.insert({n.vertex, n.time});
    EXPECT_EQ(nodes, levels.vertices);
    EXPECT_EQ(mdd.nodes().front().vertex, start);
    EXPECT_EQ(mdd.nodes().back().vertex, goal);
    for (Timestep t = 0; t < cost; ++t) {
      EXPECT_EQ(mdd.statesAt(t), levels.states[t].size()) << "t " << t;
      EXPECT_EQ(mdd.motionsAt(t), levels.motions[t].size()) << "t " << t;
      for (const bool motion : {false, true}) {
        const auto& level = motion ? levels.motions[t] : levels.states[t];
        for (const PlaceKey& k : level) {
          const Place p = std::get<1>(k) == kNoEdge
                              ? vertexPlace(std::get<0>(k))
                              : Place{r.source(std::get<1>(k)), std::get<1>(k), std::get<2>(k)};
          EXPECT_EQ(mdd.onlyPlace(p, motion, t), level.size() == 1);
          (level.size() == 1 ? singles : multi)++;
        }
      }
    }
    // From the cost on, the goal only.
    EXPECT_EQ(mdd.statesAt(cost + 3), 1u);
    EXPECT_TRUE(mdd.onlyPlace(vertexPlace(goal), false, cost + 3));
    EXPECT_TRUE(mdd.onlyPlace(vertexPlace(goal), true, cost));
    EXPECT_FALSE(mdd.onlyPlace(vertexPlace((goal + 1) % 9), false, cost));
    ++compared;
  }
  EXPECT_GT(compared, 150);
  EXPECT_GT(singles, 100);
  EXPECT_GT(multi, 100);
}

TEST(Mdd, EmptyWhenTheCostIsTooLowOrTheStartIsForbidden) {
  const Roadmap r = tinyRoadmap(false);
  const DistanceTable d(r, 8);
  ConstraintTable table(8);
  EXPECT_TRUE(Mdd(r, 0, d, table, 3).empty());  // 0 -> 8 takes 4 steps
  EXPECT_FALSE(Mdd(r, 0, d, table, 4).empty());
  // Six shortest paths: the middle level has three vertices.
  const Mdd m(r, 0, d, table, 4);
  EXPECT_EQ(m.statesAt(0), 1u);
  EXPECT_EQ(m.statesAt(2), 3u);
  EXPECT_EQ(m.motionsAt(1), 4u);
  table.forbidVertex(0, 0);
  EXPECT_TRUE(Mdd(r, 0, d, table, 4).empty());
  // The goal held until time 5: the diagram must arrive later.
  ConstraintTable late(8);
  late.forbidVertex(8, 5);
  EXPECT_TRUE(Mdd(r, 0, d, late, 5).empty());
  EXPECT_FALSE(Mdd(r, 0, d, late, 6).empty());
}

}  // namespace
}  // namespace mrmp
