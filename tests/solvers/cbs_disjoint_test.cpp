// Disjoint splitting: the positive constraint in the constraint table and the low-level
// searches, and CBS's positive branches. Random instances against vanilla CBS are in
// cbs_improvements_test.cpp and cbs_corridor_test.cpp.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "cbs_option_checks.hpp"
#include "corridor_roadmap.hpp"
#include "grid_instances.hpp"
#include "mrmp/constraint.hpp"
#include "mrmp/solvers/constraint_table.hpp"
#include "mrmp/solvers/distance_table.hpp"
#include "mrmp/solvers/mdd.hpp"
#include "mrmp/solvers/sipp.hpp"
#include "mrmp/solvers/solver_registry.hpp"
#include "mrmp/solvers/space_time_astar.hpp"
#include "solve_check.hpp"

namespace mrmp {
namespace {

using testing::expectValid;
using testing::gridProblem;
using testing::parseRows;
using testing::solveWith;

TEST(DisjointConstraintTable, RequirementForbidsEveryOtherVertexThen) {
  const Roadmap r = testing::pocketCorridor(/*shortcut=*/false);
  ConstraintTable table(4);
  EXPECT_FALSE(table.hasRequirements());
  table.add(Constraint{0, ConstraintKind::Positive, 5, kNoVertex, 3}, r);
  EXPECT_TRUE(table.hasRequirements());
  EXPECT_FALSE(table.empty());
  for (VertexId v = 0; v < 6; ++v) {
    EXPECT_EQ(table.vertexForbidden(v, 3), v != 5) << v;
    EXPECT_FALSE(table.vertexForbidden(v, 2)) << v;
    EXPECT_FALSE(table.vertexForbidden(v, 4)) << v;
  }
  EXPECT_EQ(table.goalFreeFrom(), 4);  // not at the goal 4 at 3
  EXPECT_GE(table.lastTime(), 3);
  // A move: at its source at t, at its target at t + 1.
  table.reset(4);
  table.add(Constraint{0, ConstraintKind::Positive, 1, 2, 6}, r);
  EXPECT_FALSE(table.vertexForbidden(1, 6));
  EXPECT_TRUE(table.vertexForbidden(2, 6));
  EXPECT_FALSE(table.vertexForbidden(2, 7));
  EXPECT_TRUE(table.vertexForbidden(1, 7));
  EXPECT_EQ(table.goalFreeFrom(), 8);
  // Two different requirements at one time: nowhere to be then.
  table.requireVertex(3, 6);
  for (VertexId v = 0; v < 6; ++v) EXPECT_TRUE(table.vertexForbidden(v, 6)) << v;
  // At the goal itself: the goal stays free from the requirement on.
  table.reset(4);
  table.requireVertex(4, 5);
  EXPECT_EQ(table.goalFreeFrom(), 0);
}

TEST(DisjointLowLevel, SearchesPassThroughTheRequiredPlace) {
  const Roadmap r = testing::pocketCorridor(/*shortcut=*/false);
  const DistanceTable h(r, 4);
  ConstraintTable table(4);
  // From 0 to 4 (4 steps), but at the pocket 5 at time 3: 0-1-2-5 (3) then 2-3-4: arrival 6.
  table.requireVertex(5, 3);
  SpaceTimeAStar astar;
  Sipp sipp;
  for (int k = 0; k < 2; ++k) {
    const LowLevelResult res = k == 0 ? astar.search(r, 0, h, table, Termination{})
                                      : sipp.search(r, 0, h, table, Termination{});
    ASSERT_EQ(res.status, LowLevelStatus::Found) << k;
    EXPECT_EQ(arrivalTime(res.path), 6) << k;
    EXPECT_TRUE(std::any_of(res.path.begin(), res.path.end(), [](const PathStep& s) {
      return s.vertex == 5 && s.time == 3;
    })) << k;
  }
  // The MDD of cost 6 has only the pocket at level 3.
  const Mdd mdd(r, 0, h, table, 6);
  ASSERT_FALSE(mdd.empty());
  EXPECT_EQ(mdd.statesAt(3), 1u);
  EXPECT_TRUE(mdd.onlyPlace(vertexPlace(5), false, 3));
  // Out of reach in time: no path.
  table.reset(4);
  table.requireVertex(5, 1);
  EXPECT_EQ(astar.search(r, 0, h, table, Termination{}).status, LowLevelStatus::NoPath);
}

TEST(CbsDisjoint, FewerNodesThanVanillaOnACrossingRoomAndTheSameCost) {
  // Agents crossing a small room with pillars.
  const GridMap map = parseRows({".....",  //
                                 ".@.@.",  //
                                 ".....",  //
                                 ".@.@.",  //
                                 "....."});
  const std::vector<testing::Cells> agents = {
      {0, 2, 4, 2}, {4, 2, 0, 2}, {2, 0, 2, 4}, {2, 4, 2, 0}};
  for (int r : {1, 2}) {
    SCOPED_TRACE("r=" + std::to_string(r));
    // At r = 2 the two agents crossing left to right only (four take vanilla CBS too long).
    const Problem p = gridProblem(
        map, r, r == 1 ? agents : std::vector<testing::Cells>(agents.begin(), agents.begin() + 2));
    const SolveResult vanilla = solveWith("cbs", p, 30);
    ASSERT_TRUE(vanilla.solved());
    for (const char* low_level : {"astar", "sipp"}) {
      SCOPED_TRACE(low_level);
      const SolveResult res =
          solveWith("cbs", p, 30, {{"disjoint_splitting", "true"}, {"low_level", low_level}});
      ASSERT_TRUE(res.solved());
      expectValid(p, res);
      EXPECT_EQ(sumOfCosts(res.solution), sumOfCosts(vanilla.solution));
      EXPECT_LT(res.stats.hl_expanded, vanilla.stats.hl_expanded);
    }
  }
}

TEST(CbsDisjoint, ParameterIsParsedAndRecorded) {
  testing::expectBooleanCbsOption("disjoint_splitting", /*in_cbsh=*/true);
}

}  // namespace
}  // namespace mrmp
