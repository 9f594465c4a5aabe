// Rectangle reasoning: the barrier constraint in the constraint table, the rectangles the
// reasoner finds, and CBS's rectangle branches on agents crossing open space on Manhattan
// paths. More random instances against vanilla CBS are in cbs_improvements_test.cpp.

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "cbs_option_checks.hpp"
#include "grid_instances.hpp"
#include "mrmp/constraint.hpp"
#include "mrmp/solvers/constraint_table.hpp"
#include "mrmp/solvers/rectangle_reasoning.hpp"
#include "mrmp/solvers/solver_registry.hpp"
#include "solve_check.hpp"

namespace mrmp {
namespace {

using detail::RectangleReasoner;
using testing::Cells;
using testing::expectValid;
using testing::gridProblem;
using testing::parseRows;
using testing::solveWith;

TEST(RectangleConstraintTable, BarrierForbidsEachPointAtItsTimeAndSkipsObstacles) {
  const Problem p = gridProblem(parseRows({".....",  //
                                           "..@..",  //
                                           "....."}),
                                1, {{0, 0, 4, 2}});
  auto cell = [&](int x, int y) { return p.setting->grid->cellVertex(x, y); };
  const Roadmap& r = p.instance.roadmap(0);
  ConstraintTable table(cell(4, 2));
  // Column x = 2 from y = 0 to y = 2: (2, 2) at 7, (2, 1) is blocked, (2, 0) at 5.
  table.add(Constraint{0, ConstraintKind::Barrier, cell(2, 0), cell(2, 2), 7}, r);
  EXPECT_TRUE(table.vertexForbidden(cell(2, 2), 7));
  EXPECT_TRUE(table.vertexForbidden(cell(2, 0), 5));
  for (Timestep t : {4, 6, 8}) {
    EXPECT_FALSE(table.vertexForbidden(cell(2, 2), t)) << t;
    EXPECT_FALSE(table.vertexForbidden(cell(2, 0), t)) << t;
  }
  EXPECT_FALSE(table.vertexForbidden(cell(1, 0), 5));
  EXPECT_EQ(table.size(), 2u);
  // A row, walked the other way: (3, 0) at 2, (2, 0) at 1, (1, 0) at 0.
  ConstraintTable row(cell(4, 2));
  row.add(Constraint{0, ConstraintKind::Barrier, cell(1, 0), cell(3, 0), 2}, r);
  EXPECT_TRUE(row.vertexForbidden(cell(3, 0), 2));
  EXPECT_TRUE(row.vertexForbidden(cell(2, 0), 1));
  EXPECT_TRUE(row.vertexForbidden(cell(1, 0), 0));
  EXPECT_EQ(row.size(), 3u);
  // Not along one row or column.
  EXPECT_THROW(row.add(Constraint{0, ConstraintKind::Barrier, cell(0, 0), cell(1, 2), 3}, r),
               std::invalid_argument);
}

// Two agents whose Manhattan paths cross the square [2, 4] x [2, 4] of an open 7 x 7 grid: one
// from (0, 2) to (6, 4), one from (2, 0) to (4, 6). Every pair of their shortest paths meets
// there, so one of them must take a step more.
GridMap openGrid() { return GridMap(7, 7); }
std::vector<Cells> crossing() { return {{0, 2, 6, 4}, {2, 0, 4, 6}}; }

// Paths of the crossing on `p` (at r = 1): agent 0 along y = 2, then up; agent 1 along x = 2,
// then right. They meet at (2, 2) at time 2: that conflict.
std::pair<Solution, Conflict> crossingPaths(const Problem& p) {
  auto cell = [&](int x, int y) { return p.setting->grid->cellVertex(x, y); };
  Solution s(2);
  for (int x = 0; x <= 6; ++x) s[0].push_back({cell(x, 2), x});
  for (int y = 3; y <= 4; ++y) s[0].push_back({cell(6, y), 6 + y - 2});
  for (int y = 0; y <= 6; ++y) s[1].push_back({cell(2, y), y});
  for (int x = 3; x <= 4; ++x) s[1].push_back({cell(x, 6), 6 + x - 2});
  return {
      s, Conflict{ConflictKind::Vertex, 2, 0, 1, vertexPlace(cell(2, 2)), vertexPlace(cell(2, 2))}};
}

TEST(RectangleReasoner, FindsTheBarriersOfTwoAgentsCrossingARectangle) {
  const Problem p = gridProblem(openGrid(), 1, crossing());
  auto cell = [&](int x, int y) { return p.setting->grid->cellVertex(x, y); };
  const auto [s, c] = crossingPaths(p);
  RectangleReasoner reasoner(p.instance, *p.conflicts);
  const auto rect = reasoner.find(c, s, nullptr, nullptr);
  ASSERT_TRUE(rect.has_value());
  EXPECT_EQ(rect->area, 9);
  EXPECT_EQ(rect->cardinal, 0);  // no MDDs given
  // Agent 0 (entering from the left) keeps off the far column x = 4 at 4, 5, 6; agent 1
  // (entering from below) off the far row y = 4 at the same times.
  auto expectBarrier = [](const Constraint& b, AgentId agent, VertexId from, VertexId to,
                          Timestep t) {
    EXPECT_EQ(b.agent, agent);
    EXPECT_EQ(b.kind, ConstraintKind::Barrier);
    EXPECT_EQ(b.from, from);
    EXPECT_EQ(b.to, to);
    EXPECT_EQ(b.t, t);
  };
  expectBarrier(rect->branches[0], 0, cell(4, 2), cell(4, 4), 6);
  expectBarrier(rect->branches[1], 1, cell(2, 4), cell(4, 4), 6);

  // Starts at different distances from the rectangle: agent 0 from (0, 3) along y = 3.
  const Problem q = gridProblem(openGrid(), 1, {{0, 3, 6, 4}, {2, 0, 4, 6}});
  Solution u = s;
  u[0].clear();
  for (int x = 0; x <= 6; ++x) u[0].push_back({cell(x, 3), x});
  u[0].push_back({cell(6, 4), 7});
  const Conflict d{ConflictKind::Vertex, 3, 0, 1, vertexPlace(cell(3, 3)), vertexPlace(cell(2, 3))};
  RectangleReasoner other(q.instance, *q.conflicts);
  EXPECT_FALSE(other.find(d, u, nullptr, nullptr).has_value());
}

// A copy of lattice roadmap `r` whose edges last `duration`, with a diagonal edge added from
// lattice point (0, 0) to (1, 1) when `diagonal`.
Roadmap latticeCopy(const Roadmap& r, Timestep duration, bool diagonal) {
  RoadmapBuilder b(r.space());
  b.setLattice(*r.lattice());
  for (VertexId v = 0; v < VertexId(r.numVertices()); ++v) {
    b.addLatticeVertex(r.latticeX(v), r.latticeY(v), r.config(v));
  }
  for (EdgeId e = 0; e < EdgeId(r.numEdges()); ++e) {
    if (r.source(e) < r.target(e)) b.addEdge(r.source(e), r.target(e), duration);
  }
  if (diagonal) b.addEdge(r.latticeVertex(0, 0), r.latticeVertex(1, 1), duration);
  return std::move(b).build();
}

TEST(RectangleReasoner, RefusesRoadmapsThatAreNotUnitFourConnectedLattices) {
  const Problem p = gridProblem(openGrid(), 1, crossing());
  const auto [s, c] = crossingPaths(p);
  const Roadmap& r = p.instance.roadmap(0);
  // The same lattice and paths: a rectangle (the reasoner test above checks which).
  Instance same = p.instance;
  RectangleReasoner on_grid(same, *p.conflicts);
  EXPECT_TRUE(on_grid.find(c, s, nullptr, nullptr).has_value());
  // One diagonal edge, or edges of two timesteps: no rectangle, whatever the paths.
  for (const auto& [duration, diagonal] : {std::pair<Timestep, bool>{1, true}, {2, false}}) {
    SCOPED_TRACE(std::to_string(duration) + (diagonal ? " diagonal" : ""));
    Instance other = p.instance;
    const auto copy = std::make_shared<const Roadmap>(latticeCopy(r, duration, diagonal));
    for (Agent& a : other.agents) a.roadmap = copy;
    RectangleReasoner reasoner(other, *p.conflicts);
    EXPECT_FALSE(reasoner.find(c, s, nullptr, nullptr).has_value());
  }
}

TEST(CbsRectangle, BarriersResolveTwoAgentsCrossingARectangle) {
  // At r = 1 one split does it. At r = 2, footprints on neighbouring lattice points collide too,
  // so agents that keep off each other's barrier may still touch, and the tree is deeper; a
  // smaller crossing keeps vanilla CBS quick there.
  const std::vector<std::pair<Problem, std::string>> cases = [] {
    std::vector<std::pair<Problem, std::string>> c;
    c.emplace_back(gridProblem(openGrid(), 1, crossing()), "r = 1");
    c.emplace_back(gridProblem(GridMap(4, 4), 2, {{0, 1, 3, 2}, {1, 0, 2, 3}}), "r = 2");
    return c;
  }();
  for (const auto& [p, name] : cases) {
    const SolveResult vanilla = solveWith("cbs", p, 30, {{"low_level", "sipp"}});
    ASSERT_TRUE(vanilla.solved()) << name;
    for (const ParamList& params :
         {ParamList{{"rectangle_reasoning", "true"}},
          ParamList{{"rectangle_reasoning", "true"}, {"prioritize_conflicts", "true"}},
          ParamList{{"rectangle_reasoning", "true"}, {"low_level", "sipp"}}}) {
      SCOPED_TRACE(name + " " + params.back().first + "=" + params.back().second);
      const SolveResult rect = solveWith("cbs", p, 30, params);
      ASSERT_TRUE(rect.solved());
      expectValid(p, rect);
      EXPECT_EQ(sumOfCosts(rect.solution), sumOfCosts(vanilla.solution));
      // Vanilla CBS tries the meeting at every point of the rectangle; the barriers decide at
      // once which agent goes around.
      if (name == "r = 1") {
        EXPECT_LE(rect.stats.hl_expanded, 3u);
      }
      EXPECT_GT(vanilla.stats.hl_expanded, 4 * rect.stats.hl_expanded);
    }
  }
}

// Random open grids (three or two obstacles, so many Manhattan paths) at r = 1 and 2: rectangle
// reasoning alone, with each low level, with the MDD classification and in cbsh keeps vanilla
// CBS's optimal cost.
TEST(CbsRectangle, OptimalOnRandomOpenGrids) {
  const int compared = testing::compareWithVanillaOnRandomGrids(
      31, 60,
      [](int trial) {
        return trial % 4 == 3 ? testing::RandomGrid{4, 4, 2, 3, 2}
                              : testing::RandomGrid{7, 7, 3, 10, 1};
      },
      {{"cbs", {{"rectangle_reasoning", "true"}}},
       {"cbs", {{"rectangle_reasoning", "true"}, {"low_level", "sipp"}}},
       {"cbs", {{"rectangle_reasoning", "true"}, {"prioritize_conflicts", "true"}}},
       {"cbs", {{"rectangle_reasoning", "true"}, {"heuristic", "cg"}}},
       {"cbs", {{"rectangle_reasoning", "true"}, {"disjoint_splitting", "true"}}},
       {"cbsh", {}},
       {"cbsh", {{"disjoint_splitting", "false"}}}});
  EXPECT_GE(compared, 40);
}

TEST(CbsRectangle, ParameterIsParsedAndRecorded) {
  testing::expectBooleanCbsOption("rectangle_reasoning", /*in_cbsh=*/true);
}

}  // namespace
}  // namespace mrmp
