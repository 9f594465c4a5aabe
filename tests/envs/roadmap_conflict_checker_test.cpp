#include "envs/roadmap_conflict_checker.hpp"

#include <gtest/gtest.h>

#include <random>

#include "envs/fcl_geometric_model.hpp"
#include "envs/lattice_conflict_checker.hpp"
#include "envs/workspace.hpp"
#include "mrmp/error.hpp"
#include "mrmp/validate.hpp"
#include "roadmaps/hybrid_grid_roadmap.hpp"

namespace mrmp {
namespace {

// A random walk of `steps` moves (waits included) on `r` from `start`.
Path randomWalk(const Roadmap& r, VertexId start, int steps, std::mt19937_64& rng) {
  Path p{{start, 0}};
  for (int i = 0; i < steps; ++i) {
    const VertexId v = p.back().vertex;
    const std::size_t k = rng() % (r.degree(v) + 1);
    if (k == r.degree(v)) {
      p.push_back({v, p.back().time + 1});
    } else {
      const EdgeId e = r.edgesBegin(v) + EdgeId(k);
      p.push_back({r.target(e), p.back().time + r.duration(e)});
    }
  }
  return p;
}

// On a lattice the table checker must give exactly the stencil checker's answers.
TEST(RoadmapConflictChecker, EqualsTheStencilsOnTheHybridGrid) {
  GridMap map(6, 5);
  map.setBlocked(2, 2);
  map.setBlocked(3, 1);
  for (int r : {1, 2, 4}) {
    for (EdgeCheck check : {EdgeCheck::Midpoint, EdgeCheck::Swept}) {
      SCOPED_TRACE("r=" + std::to_string(r));
      HybridGridParams p;
      p.resolution = r;
      const auto grid = buildHybridGridRoadmap(map, p);
      const auto body = std::make_shared<const RobotBody>(RobotBody::square());
      Instance inst;
      for (int a = 0; a < 3; ++a)
        inst.agents.push_back({grid.roadmap, VertexId(a), VertexId(a), ""});
      const RoadmapConflictChecker table(inst, {body, body, body}, check);
      const LatticeConflictChecker stencil(inst, {body, body, body}, check);
      EXPECT_EQ(table.numTypes(), 1);
      std::mt19937_64 rng(r);
      std::vector<Place> x, y;
      for (int trial = 0; trial < 200; ++trial) {
        const auto nv = grid.roadmap->numVertices();
        Solution sol;
        for (int a = 0; a < 3; ++a)
          sol.push_back(randomWalk(*grid.roadmap, VertexId(rng() % nv), 6, rng));
        const auto c1 = table.firstConflict(sol);
        const auto c2 = stencil.firstConflict(sol);
        ASSERT_EQ(c1.has_value(), c2.has_value());
        if (c1) {
          EXPECT_EQ(c1->t, c2->t);
          EXPECT_EQ(c1->kind, c2->kind);
          EXPECT_EQ(c1->a, c2->a);
          EXPECT_EQ(c1->b, c2->b);
          EXPECT_EQ(c1->place_a, c2->place_a);
          EXPECT_EQ(c1->place_b, c2->place_b);
        }
        EXPECT_EQ(table.pathsConflict(0, sol[0], 1, sol[1]),
                  stencil.pathsConflict(0, sol[0], 1, sol[1]));
        const Place s = vertexPlace(sol[0].back().vertex);
        x.clear();
        y.clear();
        table.conflictingStates(0, s, 1, x);
        stencil.conflictingStates(0, s, 1, y);
        auto order = [](const Place& a, const Place& b) {
          return std::tie(a.vertex, a.edge, a.step) < std::tie(b.vertex, b.edge, b.step);
        };
        std::sort(x.begin(), x.end(), order);
        std::sort(y.begin(), y.end(), order);
        EXPECT_EQ(x, y);
        const VertexId u = sol[0][0].vertex, w = sol[0][1].vertex;
        const Place m = u == w ? vertexPlace(u) : Place{u, grid.roadmap->findEdge(u, w), 0};
        x.clear();
        y.clear();
        table.conflictingMotions(0, m, 1, x);
        stencil.conflictingMotions(0, m, 1, y);
        std::sort(x.begin(), x.end(), order);
        std::sort(y.begin(), y.end(), order);
        EXPECT_EQ(x, y);
      }
    }
  }
}

// Multi-timestep edges and two robot types: the table agrees with the geometry itself.
TEST(RoadmapConflictChecker, AgreesWithTheGeometryOnMultiStepEdgesAndMixedTeams) {
  // A small SE2 roadmap: a ring of vertices with long and short edges.
  RoadmapBuilder b(ConfigSpace::SE2);
  const int n = 8;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * 3.14159265358979 * i / n;
    const double c[3] = {2 + 1.5 * std::cos(a), 2 + 1.5 * std::sin(a), a};
    b.addVertex(c);
  }
  for (int i = 0; i < n; ++i) b.addEdge(VertexId(i), VertexId((i + 1) % n), 1 + i % 3);
  b.addEdge(0, 4, 3);
  b.addEdge(2, 6, 4);
  auto roadmap = std::make_shared<const Roadmap>(std::move(b).build());
  const auto car = std::make_shared<const RobotBody>(
      "car", std::vector<Shape>{Shape::box(0.8, 0.3, 0.5)}, ConfigSpace::SE2);
  const auto disc = std::make_shared<const RobotBody>(
      "disc", std::vector<Shape>{Shape::cylinder(0.3, 0.5)}, ConfigSpace::SE2);
  Instance inst;
  inst.agents = {{roadmap, 0, 0, ""}, {roadmap, 1, 1, ""}};
  for (EdgeCheck check : {EdgeCheck::Midpoint, EdgeCheck::Swept}) {
    const RoadmapConflictChecker checker(inst, {car, disc}, check);
    EXPECT_EQ(checker.numTypes(), 2);
    const FclGeometricModel geometry(Workspace{}, {car, disc});
    ValidationOptions vo;
    vo.edge_check = check;
    vo.check_obstacles = false;
    std::mt19937_64 rng(5);
    int conflicts = 0;
    for (int trial = 0; trial < 150; ++trial) {
      Solution sol = {randomWalk(*roadmap, VertexId(rng() % n), 4, rng),
                      randomWalk(*roadmap, VertexId(rng() % n), 4, rng)};
      Instance two = inst;
      two.agents[0].start = sol[0].front().vertex;
      two.agents[0].goal = sol[0].back().vertex;
      two.agents[1].start = sol[1].front().vertex;
      two.agents[1].goal = sol[1].back().vertex;
      const bool geo = !validateSolution(two, sol, geometry, vo).valid;
      const bool table = checker.firstConflict(sol).has_value();
      EXPECT_EQ(table, geo) << "trial " << trial;
      EXPECT_EQ(checker.pathsConflict(0, sol[0], 1, sol[1]), geo);
      conflicts += geo;
    }
    EXPECT_GT(conflicts, 10);
    EXPECT_LT(conflicts, 140);
  }
}

TEST(RoadmapConflictChecker, NeedsABodyPerAgent) {
  RoadmapBuilder b(ConfigSpace::R2);
  const double c[2] = {0, 0};
  b.addVertex(c);
  Instance inst;
  inst.agents = {{std::make_shared<const Roadmap>(std::move(b).build()), 0, 0, ""}};
  EXPECT_THROW(RoadmapConflictChecker(inst, {}), InputError);
  EXPECT_THROW(RoadmapConflictChecker(inst, {nullptr}), InputError);
}

}  // namespace
}  // namespace mrmp
