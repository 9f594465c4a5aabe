// SIPP against space-time A*: the same cost (or both NoPath) on hundreds of random queries over
// hybrid grid roadmaps at r = 1, 2, 4 and PRM roadmaps with multi-timestep edges, every SIPP path
// checked step by step against its constraint table; and the search's own rules.

#include "mrmp/solvers/sipp.hpp"

#include <gtest/gtest.h>

#include "corridor_roadmap.hpp"
#include "two_route_grid.hpp"

#include <atomic>
#include <cmath>
#include <random>
#include <string>

#include "mrmp/grid_map.hpp"
#include "mrmp/roadmaps/hybrid_grid_roadmap.hpp"
#include "mrmp/roadmaps/prm_roadmap.hpp"
#include "mrmp/solvers/space_time_astar.hpp"

namespace mrmp {
namespace {

using Rng = std::mt19937_64;

int uniform(Rng& rng, int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }
bool chance(Rng& rng, double p) { return std::uniform_real_distribution<double>(0, 1)(rng) < p; }

// Whether `path` goes from `start` to `goal` by waits and edges the table allows, and may stay
// at the goal forever afterwards. Returns the first violation, or "" when there is none.
std::string violation(const Roadmap& r, const ConstraintTable& table, VertexId start, VertexId goal,
                      const Path& path) {
  if (path.empty() || path.front().vertex != start || path.front().time != 0) return "bad start";
  if (path.back().vertex != goal) return "does not end at the goal";
  if (path.back().time < table.goalFreeFrom()) return "ends before the goal stays free";
  for (std::size_t i = 0; i < path.size(); ++i) {
    const PathStep& s = path[i];
    if (table.vertexForbidden(s.vertex, s.time))
      return "forbidden vertex at step " + std::to_string(i);
    if (i == 0) continue;
    const PathStep& p = path[i - 1];
    if (p.vertex == s.vertex) {
      if (s.time != p.time + 1) return "wait of more than one step";
      if (table.waitForbidden(p.vertex, p.time))
        return "forbidden wait at step " + std::to_string(i);
    } else {
      const EdgeId e = r.findEdge(p.vertex, s.vertex);
      if (e == kNoEdge) return "not an edge at step " + std::to_string(i);
      if (s.time != p.time + r.duration(e)) return "wrong duration at step " + std::to_string(i);
      if (table.edgeForbidden(e, p.time)) return "forbidden edge at step " + std::to_string(i);
    }
  }
  return "";
}

// Random restrictions in the shapes the solvers produce: phantom agents walking the roadmap
// (their vertices, the edges that swap with them, waits where they pass), scattered single
// entries, a few permanent ones (agents resting for good), and entries at the goal late in time.
void randomTable(Rng& rng, const Roadmap& r, VertexId start, VertexId goal, ConstraintTable& t) {
  t.reset(goal);
  const int n = int(r.numVertices());
  const int horizon = uniform(rng, 5, 60);
  const int walkers = uniform(rng, 0, 6);
  for (int w = 0; w < walkers; ++w) {
    VertexId v = VertexId(uniform(rng, 0, n - 1));
    Timestep time = uniform(rng, 0, horizon / 2);
    while (time < horizon) {
      t.forbidVertex(v, time);
      if (r.degree(v) == 0 || chance(rng, 0.3)) {
        t.forbidWait(v, time);
        ++time;
        continue;
      }
      const EdgeId e = r.edgesBegin(v) + EdgeId(uniform(rng, 0, int(r.degree(v)) - 1));
      const VertexId u = r.target(e);
      const Timestep d = r.duration(e);
      t.forbidEdge(r.reverse(e), time);  // the swap
      for (Timestep k = 1; k < d; ++k) t.forbidEdge(r.reverse(e), time + k);
      v = u;
      time += d;
    }
  }
  const int singles = uniform(rng, 0, n / 2);
  for (int i = 0; i < singles; ++i) {
    const VertexId v = VertexId(uniform(rng, 0, n - 1));
    const Timestep time = uniform(rng, 0, horizon);
    switch (uniform(rng, 0, 2)) {
      case 0:
        t.forbidVertex(v, time);
        break;
      case 1:
        t.forbidWait(v, time);
        break;
      default:
        if (r.degree(v) > 0) {
          t.forbidEdge(r.edgesBegin(v) + EdgeId(uniform(rng, 0, int(r.degree(v)) - 1)), time);
        }
    }
  }
  if (chance(rng, 0.4)) {
    const int perms = uniform(rng, 1, 4);
    for (int i = 0; i < perms; ++i) {
      const VertexId v = VertexId(uniform(rng, 0, n - 1));
      const Timestep time = uniform(rng, 0, horizon);
      const int kind = uniform(rng, 0, 2);
      if (kind == 0 && v != goal) t.forbidVertexFrom(v, time);
      if (kind == 1 && v != goal) t.forbidWaitFrom(v, time);
      if (kind == 2 && r.degree(v) > 0) t.forbidEdgeFrom(r.edgesBegin(v), time);
    }
  }
  if (chance(rng, 0.5)) t.forbidVertex(goal, uniform(rng, horizon, 3 * horizon));  // late
  if (chance(rng, 0.2)) t.forbidWait(goal, uniform(rng, horizon, 3 * horizon));
  if (chance(rng, 0.05)) t.forbidVertexFrom(goal, uniform(rng, 0, 3 * horizon));  // never free
  if (chance(rng, 0.1)) {
    // Wall the goal in for good: NoPath unless the start is inside, proven by exhausting.
    for (EdgeId e = r.edgesBegin(goal); e < r.edgesEnd(goal); ++e) {
      if (r.target(e) != start) t.forbidVertexFrom(r.target(e), uniform(rng, 0, 3));
    }
  }
  if (!chance(rng, 0.03)) {
    // Keep the start free at time 0 in almost every query (the table has no removal: rebuild).
    ConstraintTable copy(goal);
    t.forEachEntry([&](ConstraintTable::EntryKind k, std::uint32_t id, Timestep time, bool perm) {
      if (k == ConstraintTable::EntryKind::Vertex && id == start && time == 0 && !perm) return;
      if (k == ConstraintTable::EntryKind::Vertex && id == start && perm && time == 0) return;
      const auto add = [&](auto timed, auto from) { (copy.*(perm ? from : timed))(id, time); };
      if (k == ConstraintTable::EntryKind::Vertex) {
        add(&ConstraintTable::forbidVertex, &ConstraintTable::forbidVertexFrom);
      } else if (k == ConstraintTable::EntryKind::Wait) {
        add(&ConstraintTable::forbidWait, &ConstraintTable::forbidWaitFrom);
      } else {
        add(&ConstraintTable::forbidEdge, &ConstraintTable::forbidEdgeFrom);
      }
    });
    t = copy;
  }
}

// Random soft entries for tie-breaking: they must never change a cost.
void randomAvoidance(Rng& rng, const Roadmap& r, ConflictAvoidanceTable& cat) {
  cat.clear();
  std::vector<Reservation> res;
  const int n = int(r.numVertices());
  const int count = uniform(rng, 0, 3 * n);
  for (int i = 0; i < count; ++i) {
    const auto kind = Reservation::Kind(uniform(rng, 0, 2));
    const std::uint32_t id = kind == Reservation::Kind::Edge
                                 ? std::uint32_t(uniform(rng, 0, int(r.numEdges()) - 1))
                                 : std::uint32_t(uniform(rng, 0, n - 1));
    res.push_back(Reservation{kind, chance(rng, 0.05), id, uniform(rng, 0, 70)});
  }
  cat.add(res);
}

struct Tally {
  int found = 0, no_path = 0;
};

// Runs `queries` random queries on `r`, comparing SIPP with A*; counts the outcomes in `tally`.
// `shared`: the SIPP object to run them with (a new one when null).
void compareOn(const Roadmap& r, std::uint64_t seed, int queries, const std::string& label,
               Tally& tally, Sipp* shared = nullptr) {
  Rng rng(seed);
  SpaceTimeAStar astar;
  Sipp own;
  Sipp& sipp = shared ? *shared : own;
  ConstraintTable table;
  ConflictAvoidanceTable cat;
  const int n = int(r.numVertices());
  for (int q = 0; q < queries; ++q) {
    const VertexId start = VertexId(uniform(rng, 0, n - 1));
    const VertexId goal = chance(rng, 0.05) ? start : VertexId(uniform(rng, 0, n - 1));
    const DistanceTable h(r, goal);
    randomTable(rng, r, start, goal, table);
    const bool soft = chance(rng, 0.5);
    if (soft) randomAvoidance(rng, r, cat);
    const ConflictAvoidanceTable* avoid = soft ? &cat : nullptr;
    const LowLevelResult a = astar.search(r, start, h, table, Termination{}, avoid);
    const LowLevelResult s = sipp.search(r, start, h, table, Termination{}, avoid);
    const std::string where = label + " query " + std::to_string(q);
    ASSERT_EQ(a.status, s.status) << where;
    if (a.status == LowLevelStatus::Found) {
      ++tally.found;
      EXPECT_EQ(arrivalTime(a.path), arrivalTime(s.path)) << where;
      EXPECT_EQ(violation(r, table, start, goal, s.path), "") << where;
    } else {
      ++tally.no_path;
    }
  }
}

GridMap randomMap(Rng& rng, int w, int h, double obstacles) {
  GridMap m(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) m.setBlocked(x, y, chance(rng, obstacles));
  }
  return m;
}

TEST(Sipp, SameCostAsSpaceTimeAStarOnHybridGrids) {
  for (int r : {1, 2, 4}) {
    Rng rng(100 + r);
    Tally total;
    for (int map = 0; map < 3; ++map) {
      HybridGridParams params;
      params.resolution = r;
      const GridMap m = randomMap(rng, r == 4 ? 6 : 9, r == 4 ? 6 : 9, 0.15);
      const HybridGridRoadmap grid = buildHybridGridRoadmap(m, params);
      if (grid.roadmap->numVertices() < 2) continue;
      compareOn(*grid.roadmap, 1000 * r + map, 70,
                "r=" + std::to_string(r) + " map " + std::to_string(map), total);
    }
    // Both outcomes are exercised at every resolution.
    EXPECT_GT(total.found, 100) << "r=" << r;
    EXPECT_GT(total.no_path, 5) << "r=" << r;
  }
}

// One object keeps its buffers from search to search (per vertex and edge of the last roadmaps
// searched): queries alternating between roadmaps of different sizes, each with its own table,
// get the same costs as A* and respect their own tables only.
TEST(Sipp, OneObjectServesQueriesOnRoadmapsOfDifferentSizes) {
  Rng rng(7);
  std::vector<HybridGridRoadmap> grids;
  for (int r : {4, 1, 2}) {
    HybridGridParams params;
    params.resolution = r;
    grids.push_back(buildHybridGridRoadmap(randomMap(rng, r == 1 ? 12 : 7, 7, 0.1), params));
  }
  Sipp sipp;
  Tally total;
  for (int round = 0; round < 40; ++round) {
    const std::size_t g = std::size_t(uniform(rng, 0, 2));
    compareOn(*grids[g].roadmap, 300 + round, 3,
              "round " + std::to_string(round) + " grid " + std::to_string(g), total, &sipp);
  }
  EXPECT_GT(total.found, 60);
}

TEST(Sipp, SameCostAsSpaceTimeAStarOnPrmRoadmapsWithLongEdges) {
  const ConfigBounds bounds{0, 10, 0, 10};
  auto state_ok = [](const double* c) { return !(c[0] > 4.5 && c[0] < 5.5 && c[1] < 7); };
  auto motion_ok = [&](const double* a, const double* b) {
    for (int i = 0; i <= 20; ++i) {
      const double p[2] = {a[0] + (b[0] - a[0]) * i / 20, a[1] + (b[1] - a[1]) * i / 20};
      if (!state_ok(p)) return false;
    }
    return true;
  };
  Tally total;
  for (std::uint64_t seed : {1, 2, 3}) {
    PrmParams params;
    params.vertices = 80;
    params.k = 6;
    params.seed = seed;
    EdgeTiming timing;
    timing.speed = 0.6;  // edges of 1 to several timesteps
    const Roadmap r = buildPrmRoadmap(ConfigSpace::R2, bounds, state_ok, motion_ok, params, timing);
    ASSERT_GT(r.maxDuration(), 2);
    compareOn(r, 50 + seed, 120, "prm " + std::to_string(seed), total);
  }
  EXPECT_GT(total.found, 200);
  EXPECT_GT(total.no_path, 10);
}

Roadmap corridor() { return testing::pocketCorridor(/*shortcut=*/true); }

// A length constraint (target reasoning) lets the agent pass its goal early but not stay there
// for good before the bound: SIPP finds A*'s cost, arriving at the goal by a move.
TEST(Sipp, HonoursALengthConstraintAsSpaceTimeAStarDoes) {
  const Roadmap r = corridor();
  const DistanceTable h(r, 4);
  ConstraintTable table(4);
  table.requireArrivalAfter(6);  // the final stay at 4 begins at 7 or later
  SpaceTimeAStar astar;
  Sipp sipp;
  const LowLevelResult a = astar.search(r, 0, h, table, Termination{});
  const LowLevelResult s = sipp.search(r, 0, h, table, Termination{});
  ASSERT_EQ(a.status, LowLevelStatus::Found);
  ASSERT_EQ(s.status, LowLevelStatus::Found);
  EXPECT_EQ(arrivalTime(s.path), arrivalTime(a.path));
  EXPECT_GE(arrivalTime(s.path), 7);
  ASSERT_GE(s.path.size(), 2u);
  EXPECT_NE(s.path[s.path.size() - 2].vertex, 4u);  // the last step moves into the goal
  EXPECT_EQ(violation(r, table, 0, 4, s.path), "");
}

TEST(Sipp, WaitsInASafeIntervalInsteadOfExpandingEveryTimestep) {
  const Roadmap r = corridor();
  const DistanceTable h(r, 4);
  ConstraintTable table(4);
  // Vertex 3 is occupied over [1, 500]: the agent waits at 2 (or takes the shortcut, which
  // arrives at 6: no, it must also wait for the goal, free from 400 on).
  for (Timestep t = 1; t <= 500; ++t) table.forbidVertex(3, t);
  for (Timestep t = 0; t < 400; ++t) table.forbidVertex(4, t);
  table.forbidEdgeFrom(r.findEdge(0, 4), 0);
  Sipp sipp;
  const LowLevelResult s = sipp.search(r, 0, h, table, Termination{});
  ASSERT_EQ(s.status, LowLevelStatus::Found);
  EXPECT_EQ(arrivalTime(s.path), 502);
  EXPECT_EQ(violation(r, table, 0, 4, s.path), "");
  EXPECT_LT(s.expanded, 20u);
  SpaceTimeAStar astar;
  const LowLevelResult a = astar.search(r, 0, h, table, Termination{});
  EXPECT_EQ(arrivalTime(a.path), 502);
  EXPECT_GT(a.expanded, 400u);
}

TEST(Sipp, PassThroughOnlyVerticesAndNoPathEnd) {
  const Roadmap r = corridor();
  const DistanceTable h(r, 4);
  Sipp sipp;
  // No waiting at 1, 2 and 3 from time 0 on and the goal busy at 4: the agent must wait at 0
  // and then run through (cost 5), never through the shortcut (forbidden).
  ConstraintTable table(4);
  for (VertexId v : {1u, 2u, 3u}) table.forbidWaitFrom(v, 0);
  table.forbidVertex(4, 4);
  table.forbidEdgeFrom(r.findEdge(0, 4), 0);
  LowLevelResult s = sipp.search(r, 0, h, table, Termination{});
  ASSERT_EQ(s.status, LowLevelStatus::Found);
  EXPECT_EQ(arrivalTime(s.path), 5);
  EXPECT_EQ(violation(r, table, 0, 4, s.path), "");
  // The corridor blocked for good at 2 and the shortcut forbidden: NoPath, proven quickly.
  table.reset(4);
  table.forbidVertexFrom(2, 0);
  table.forbidEdgeFrom(r.findEdge(0, 4), 0);
  s = sipp.search(r, 0, h, table, Termination{});
  EXPECT_EQ(s.status, LowLevelStatus::NoPath);
  EXPECT_LT(s.expanded, 20u);
  // The goal never stays free; the start forbidden at time 0.
  table.reset(4);
  table.forbidVertexFrom(4, 30);
  EXPECT_EQ(sipp.search(r, 0, h, table, Termination{}).status, LowLevelStatus::NoPath);
  table.reset(4);
  table.forbidVertex(0, 0);
  EXPECT_EQ(sipp.search(r, 0, h, table, Termination{}).status, LowLevelStatus::NoPath);
}

TEST(Sipp, ExpansionLimitAndStopFlag) {
  const Roadmap r = corridor();
  ConstraintTable table(4);
  LowLevelParams limit;
  limit.max_expansions = 2;
  Sipp limited(limit);
  EXPECT_EQ(limited.search(r, 0, DistanceTable(r, 4), table, Termination{}).status,
            LowLevelStatus::ExpansionLimit);
  // A line of 600 vertices: more than 256 expansions, so the stop flag is read.
  RoadmapBuilder b(ConfigSpace::R2);
  for (int i = 0; i < 600; ++i) {
    const double c[2] = {double(i), 0.0};
    b.addVertex(c);
    if (i > 0) b.addEdge(VertexId(i - 1), VertexId(i));
  }
  const Roadmap line = std::move(b).build();
  std::atomic<bool> stop{true};
  Termination term;
  term.setStopFlag(&stop);
  Sipp sipp;
  table.reset(599);
  EXPECT_EQ(sipp.search(line, 0, DistanceTable(line, 599), table, term).status,
            LowLevelStatus::Stopped);
  EXPECT_EQ(sipp.search(line, 0, DistanceTable(line, 599), table, Termination{}).status,
            LowLevelStatus::Found);
}

TEST(Sipp, TiesGoToFewerConflictsWithOtherAgents) {
  // A 2x3 grid: two equally short routes from 0 to 5; another agent sits on the upper one.
  const Roadmap r = testing::twoRouteGrid();
  const DistanceTable h(r, 5);
  Sipp sipp;
  ConstraintTable table(5);
  // The upper route passes 1 at time 1, the lower one 4 at time 2.
  for (VertexId blocker : {1u, 4u}) {
    for (bool permanent : {true, false}) {
      const Timestep when = blocker == 1 ? 1 : 2;
      ConflictAvoidanceTable cat;
      cat.add({Reservation{Reservation::Kind::Vertex, permanent, blocker, permanent ? 0 : when}});
      const auto res = sipp.search(r, 0, h, table, Termination{}, &cat);
      ASSERT_EQ(res.status, LowLevelStatus::Found);
      EXPECT_EQ(arrivalTime(res.path), 3);
      for (const PathStep& s : res.path) EXPECT_NE(s.vertex, blocker);
    }
  }
  // A soft conflict on the upper route's edge 1 -> 2 at its time 1.
  ConflictAvoidanceTable cat;
  cat.add({Reservation{Reservation::Kind::Edge, false, r.findEdge(1, 2), 1}});
  const auto res = sipp.search(r, 0, h, table, Termination{}, &cat);
  ASSERT_EQ(res.status, LowLevelStatus::Found);
  EXPECT_EQ(res.path[1].vertex, 3u);
}

}  // namespace
}  // namespace mrmp
