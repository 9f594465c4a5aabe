#include "mrmp/solvers/space_time_astar.hpp"

#include <gtest/gtest.h>

#include "corridor_roadmap.hpp"
#include "two_route_grid.hpp"

namespace mrmp {
namespace {

Roadmap corridor() { return testing::pocketCorridor(/*shortcut=*/true); }

TEST(SpaceTimeAStar, ShortestPathWithoutConstraints) {
  const Roadmap r = corridor();
  const DistanceTable h(r, 4);
  EXPECT_EQ(h[0], 4);
  EXPECT_EQ(h[5], 3);
  SpaceTimeAStar astar;
  ConstraintTable table(4);
  const auto res = astar.search(r, 0, h, table, Termination{});
  ASSERT_EQ(res.status, LowLevelStatus::Found);
  EXPECT_EQ(arrivalTime(res.path), 4);
  EXPECT_EQ(res.path.front().vertex, 0u);
  EXPECT_EQ(res.path.back().vertex, 4u);
}

TEST(SpaceTimeAStar, VertexEdgeAndWaitConstraints) {
  const Roadmap r = corridor();
  const DistanceTable h(r, 4);
  SpaceTimeAStar astar;
  ConstraintTable table(4);
  table.forbidVertex(2, 2);  // must wait somewhere or step aside
  auto res = astar.search(r, 0, h, table, Termination{});
  ASSERT_EQ(res.status, LowLevelStatus::Found);
  EXPECT_EQ(arrivalTime(res.path), 5);
  for (const PathStep& s : res.path) EXPECT_FALSE(s.vertex == 2 && s.time == 2);
  // Forbid every way of being at 1 at time 1 and of waiting at 0 over [0, 1]: the agent must
  // take a later start.
  table.reset(4);
  table.forbidEdge(r.findEdge(0, 1), 0);
  table.forbidWait(0, 0);
  res = astar.search(r, 0, h, table, Termination{});
  ASSERT_EQ(res.status, LowLevelStatus::Found);
  // Only the long shortcut (6) starts at time 0.
  EXPECT_EQ(arrivalTime(res.path), 6);
  EXPECT_EQ(res.path[1].vertex, 4u);
  EXPECT_EQ(res.path[1].time, 6);
}

TEST(SpaceTimeAStar, GoalRuleWaitsUntilTheGoalStaysFree) {
  const Roadmap r = corridor();
  const DistanceTable h(r, 4);
  SpaceTimeAStar astar;
  ConstraintTable table(4);
  table.forbidVertex(4, 9);  // someone passes the goal at time 9
  const auto res = astar.search(r, 0, h, table, Termination{});
  ASSERT_EQ(res.status, LowLevelStatus::Found);
  EXPECT_EQ(arrivalTime(res.path), 10);
  EXPECT_EQ(table.goalFreeFrom(), 10);
}

TEST(SpaceTimeAStar, UnsatisfiableQueriesEndWithNoPath) {
  const Roadmap r = corridor();
  SpaceTimeAStar astar;
  // The goal is blocked forever from time 3.
  ConstraintTable table(4);
  table.forbidVertexFrom(4, 3);
  EXPECT_EQ(astar.search(r, 0, DistanceTable(r, 4), table, Termination{}).status,
            LowLevelStatus::NoPath);
  // The corridor is blocked forever at 2 from time 0 and the shortcut's start is forbidden from
  // time 0: the goal is unreachable; the merged state space is finite, so the search ends.
  table.reset(4);
  table.forbidVertexFrom(2, 0);
  table.forbidEdgeFrom(r.findEdge(0, 4), 0);
  table.forbidEdgeFrom(r.findEdge(1, 0), 0);
  const auto res = astar.search(r, 0, DistanceTable(r, 4), table, Termination{});
  EXPECT_EQ(res.status, LowLevelStatus::NoPath);
  EXPECT_LT(res.expanded, 100u);
  // A start that is forbidden at time 0.
  table.reset(4);
  table.forbidVertex(0, 0);
  EXPECT_EQ(astar.search(r, 0, DistanceTable(r, 4), table, Termination{}).status,
            LowLevelStatus::NoPath);
}

TEST(SpaceTimeAStar, ExpansionLimitAndStopFlag) {
  const Roadmap r = corridor();
  SpaceTimeAStar limited(LowLevelParams{2});
  ConstraintTable table(4);
  EXPECT_EQ(limited.search(r, 0, DistanceTable(r, 4), table, Termination{}).status,
            LowLevelStatus::ExpansionLimit);
  // The stop flag is read every 1024 expansions: a long wait for the goal to become free.
  table.forbidVertex(4, 100000);
  std::atomic<bool> stop{true};
  Termination term;
  term.setStopFlag(&stop);
  SpaceTimeAStar astar;
  EXPECT_EQ(astar.search(r, 0, DistanceTable(r, 4), table, term).status, LowLevelStatus::Stopped);
}

TEST(SpaceTimeAStar, TiesGoToFewerConflictsWithOtherAgents) {
  // A 2x3 grid: two equally short routes from 0 to 5; another agent sits on the upper one.
  const Roadmap r = testing::twoRouteGrid();
  const DistanceTable h(r, 5);
  SpaceTimeAStar astar;
  ConstraintTable table(5);
  for (VertexId blocker : {1u, 4u}) {
    ConflictAvoidanceTable cat;
    cat.add({Reservation{Reservation::Kind::Vertex, true, blocker, 0}});  // occupied all along
    const auto res = astar.search(r, 0, h, table, Termination{}, &cat);
    ASSERT_EQ(res.status, LowLevelStatus::Found);
    EXPECT_EQ(arrivalTime(res.path), 3);
    for (const PathStep& s : res.path) EXPECT_NE(s.vertex, blocker);
  }
}

}  // namespace
}  // namespace mrmp
