#include "mrmp/envs/lattice_conflict_checker.hpp"

#include <gtest/gtest.h>

#include <random>

#include "mrmp/envs/fcl_geometric_model.hpp"
#include "mrmp/envs/workspace.hpp"
#include "mrmp/error.hpp"
#include "mrmp/validate.hpp"
#include "mrmp/roadmaps/hybrid_grid_roadmap.hpp"

namespace mrmp {
namespace {

// Agents on an empty map at resolution r with the study's square robot.
struct Team {
  HybridGridRoadmap grid;
  Instance instance;
  std::shared_ptr<const RobotBody> robot;
  std::unique_ptr<LatticeConflictChecker> checker;
  std::unique_ptr<FclGeometricModel> geometry;

  Team(int width, int height, int r, int agents, EdgeCheck check = EdgeCheck::Midpoint,
       double side = 0.5) {
    HybridGridParams p;
    p.resolution = r;
    p.footprint = side;
    grid = buildHybridGridRoadmap(GridMap(width, height), p);
    robot = std::make_shared<const RobotBody>(RobotBody::square(side));
    std::vector<std::shared_ptr<const RobotBody>> bodies;
    for (int a = 0; a < agents; ++a) {
      // Starts and goals are irrelevant to the checker; any distinct vertices do.
      instance.agents.push_back(Agent{grid.roadmap, VertexId(a), VertexId(a), ""});
      bodies.push_back(robot);
    }
    checker = std::make_unique<LatticeConflictChecker>(instance, bodies, check);
    geometry = std::make_unique<FclGeometricModel>(gridWorkspace(GridMap(width, height)), bodies);
  }

  VertexId at(int ix, int iy) const { return grid.roadmap->latticeVertex(ix, iy); }
  // A path through lattice points, one per timestep.
  Path path(std::initializer_list<std::pair<int, int>> pts) const {
    Path p;
    Timestep t = 0;
    for (auto [x, y] : pts) p.push_back(PathStep{at(x, y), t++});
    return p;
  }
};

TEST(LatticeConflictChecker, ResolutionOneIsClassicMapf) {
  Team s(5, 5, 1, 2);
  EXPECT_EQ(s.checker->vertexStencilSize(0, 1), 1);
  // Same vertex at the same time.
  auto c = s.checker->firstConflict({s.path({{0, 0}, {1, 0}}), s.path({{2, 0}, {1, 0}})});
  ASSERT_TRUE(c);
  EXPECT_EQ(c->kind, ConflictKind::Vertex);
  EXPECT_EQ(c->t, 1);
  EXPECT_EQ(c->place_a.vertex, s.at(1, 0));
  // Swapping.
  c = s.checker->firstConflict({s.path({{0, 0}, {1, 0}}), s.path({{1, 0}, {0, 0}})});
  ASSERT_TRUE(c);
  EXPECT_EQ(c->kind, ConflictKind::Motion);
  EXPECT_EQ(c->t, 0);
  EXPECT_FALSE(c->place_a.atVertex());
  // Following in a line is allowed.
  EXPECT_FALSE(s.checker->firstConflict(
      {s.path({{1, 0}, {2, 0}, {3, 0}}), s.path({{0, 0}, {1, 0}, {2, 0}})}));
  // Perpendicular following is allowed (the midpoint squares only touch).
  EXPECT_FALSE(s.checker->firstConflict({s.path({{1, 1}, {2, 1}}), s.path({{1, 2}, {1, 1}})}));
  // Different vertices never conflict.
  EXPECT_FALSE(s.checker->firstConflict({s.path({{0, 0}}), s.path({{1, 0}})}));
}

TEST(LatticeConflictChecker, ResolutionTwoAdjacentVerticesTouchOnly) {
  Team s(5, 5, 2, 2);
  EXPECT_EQ(s.checker->vertexStencilSize(0, 1), 1);
  EXPECT_FALSE(s.checker->firstConflict({s.path({{2, 2}}), s.path({{3, 2}})}));
  EXPECT_FALSE(s.checker->firstConflict({s.path({{2, 2}}), s.path({{3, 3}})}));
  EXPECT_TRUE(s.checker->firstConflict({s.path({{2, 2}}), s.path({{2, 2}})}));
  // Moving side by side, 0.5 apart: no conflict.
  EXPECT_FALSE(s.checker->firstConflict({s.path({{2, 2}, {3, 2}}), s.path({{2, 3}, {3, 3}})}));
  // Head-on along a line: midpoints coincide over the swap.
  EXPECT_TRUE(s.checker->firstConflict({s.path({{2, 2}, {3, 2}}), s.path({{3, 2}, {2, 2}})}));
}

TEST(LatticeConflictChecker, ResolutionFourNeighboursConflict) {
  Team s(5, 5, 4, 2);
  EXPECT_EQ(s.checker->vertexStencilSize(0, 1), 9);
  // 0.25 apart: overlap.
  auto c = s.checker->firstConflict({s.path({{4, 4}}), s.path({{5, 4}})});
  ASSERT_TRUE(c);
  EXPECT_EQ(c->kind, ConflictKind::Vertex);
  EXPECT_EQ(c->place_a.vertex, s.at(4, 4));
  EXPECT_EQ(c->place_b.vertex, s.at(5, 4));
  EXPECT_TRUE(s.checker->firstConflict({s.path({{4, 4}}), s.path({{5, 5}})}));
  // Two steps (0.5) apart: touching only.
  EXPECT_FALSE(s.checker->firstConflict({s.path({{4, 4}}), s.path({{6, 4}})}));
  EXPECT_FALSE(s.checker->firstConflict({s.path({{4, 4}}), s.path({{6, 6}})}));
}

TEST(LatticeConflictChecker, AgentsKeepOccupyingTheirGoals) {
  Team s(6, 1, 1, 2);
  // Agent 0 stops at (2,0) at t = 2; agent 1 passes through (2,0) at t = 4.
  auto c = s.checker->firstConflict(
      {s.path({{0, 0}, {1, 0}, {2, 0}}), s.path({{5, 0}, {4, 0}, {4, 0}, {3, 0}, {2, 0}})});
  ASSERT_TRUE(c);
  EXPECT_EQ(c->kind, ConflictKind::Vertex);
  EXPECT_EQ(c->t, 4);
  EXPECT_EQ(c->a, 0u);
  EXPECT_EQ(c->place_a.vertex, s.at(2, 0));
  // Without the late arrival there is no conflict.
  EXPECT_FALSE(s.checker->firstConflict(
      {s.path({{0, 0}, {1, 0}, {2, 0}}), s.path({{5, 0}, {4, 0}, {4, 0}, {3, 0}})}));
}

TEST(LatticeConflictChecker, FirstConflictIsEarliestThenVertexThenLowestIds) {
  Team s(6, 6, 1, 4);
  // Agents 2 and 3 collide at t = 1 (vertex); agents 0 and 1 swap over [1, 2].
  const Solution sol = {s.path({{0, 0}, {1, 0}, {2, 0}}), s.path({{3, 0}, {2, 0}, {1, 0}}),
                        s.path({{0, 2}, {1, 2}}), s.path({{2, 2}, {1, 2}})};
  auto c = s.checker->firstConflict(sol);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->t, 1);
  EXPECT_EQ(c->kind, ConflictKind::Vertex);
  EXPECT_EQ(c->a, 2u);
  EXPECT_EQ(c->b, 3u);
}

// The stencils must say exactly what the geometry says, for states and for motions.
TEST(LatticeConflictChecker, StencilsAgreeWithFclGeometry) {
  for (int r : {1, 2, 3, 4}) {
    for (EdgeCheck check : {EdgeCheck::Midpoint, EdgeCheck::Swept}) {
      SCOPED_TRACE("r=" + std::to_string(r) + (check == EdgeCheck::Swept ? " swept" : " midpoint"));
      Team s(4, 4, r, 2, check);
      const Roadmap& rm = *s.grid.roadmap;
      std::mt19937_64 rng(7);
      std::vector<Place> states, motions;
      for (int trial = 0; trial < 300; ++trial) {
        const VertexId u = VertexId(rng() % rm.numVertices());
        const VertexId v = VertexId(rng() % rm.numVertices());
        // States.
        const bool overlap = s.geometry->overlap(0, rm.config(u), 1, rm.config(v));
        EXPECT_EQ(s.checker->pathsConflict(0, {{u, 0}}, 1, {{v, 0}}), overlap);
        states.clear();
        s.checker->conflictingStates(0, vertexPlace(u), 1, states);
        const bool listed = std::find(states.begin(), states.end(), vertexPlace(v)) != states.end();
        EXPECT_EQ(listed, overlap);
        // Motions: a random edge (or wait) from u and one from v.
        auto pick = [&](VertexId x) {
          const std::size_t d = rm.degree(x);
          const std::size_t k = rng() % (d + 1);
          return k == d ? x : rm.target(rm.edgesBegin(x) + EdgeId(k));
        };
        const VertexId u2 = pick(u), v2 = pick(v);
        ValidationOptions vo;
        vo.edge_check = check;
        Instance two;
        two.agents = {Agent{s.grid.roadmap, u, u2, ""}, Agent{s.grid.roadmap, v, v2, ""}};
        const Solution sol = {{{u, 0}, {u2, 1}}, {{v, 0}, {v2, 1}}};
        const bool geo = !validateSolution(two, sol, *s.geometry, vo).valid;
        EXPECT_EQ(s.checker->pathsConflict(0, sol[0], 1, sol[1]), geo)
            << "u=" << u << " u2=" << u2 << " v=" << v << " v2=" << v2;
        // The motion sets list v's motion exactly when the motions (not the end states) collide.
        const double* cu = rm.config(u);
        const double* cu2 = rm.config(u2);
        const double* cv = rm.config(v);
        const double* cv2 = rm.config(v2);
        bool motion_hit;
        if (check == EdgeCheck::Midpoint) {
          const double mu[2] = {(cu[0] + cu2[0]) / 2, (cu[1] + cu2[1]) / 2};
          const double mv[2] = {(cv[0] + cv2[0]) / 2, (cv[1] + cv2[1]) / 2};
          motion_hit = s.geometry->overlap(0, mu, 1, mv);
        } else {
          motion_hit = s.geometry->motionsOverlap(0, cu, cu2, 1, cv, cv2);
        }
        motions.clear();
        const Place mu = u == u2 ? vertexPlace(u) : Place{u, rm.findEdge(u, u2), 0};
        const Place mv = v == v2 ? vertexPlace(v) : Place{v, rm.findEdge(v, v2), 0};
        s.checker->conflictingMotions(0, mu, 1, motions);
        const bool mlisted = std::find(motions.begin(), motions.end(), mv) != motions.end();
        EXPECT_EQ(mlisted, motion_hit) << "u=" << u << " u2=" << u2 << " v=" << v << " v2=" << v2;
      }
    }
  }
}

TEST(LatticeConflictChecker, RejectsUnsuitableInstances) {
  Team s(3, 3, 1, 2);
  std::vector<std::shared_ptr<const RobotBody>> bodies = {s.robot};
  EXPECT_THROW(LatticeConflictChecker(s.instance, bodies), InputError);  // one body for 2 agents
  Instance other = s.instance;
  HybridGridParams p;
  other.agents[1].roadmap = buildHybridGridRoadmap(GridMap(3, 3), p).roadmap;
  EXPECT_THROW(LatticeConflictChecker(other, {s.robot, s.robot}), InputError);
}

}  // namespace
}  // namespace mrmp
