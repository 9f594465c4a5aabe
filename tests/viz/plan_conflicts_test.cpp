// Every conflict of a plan, merged into episodes.

#include "mrmp/viz/plan_conflicts.hpp"

#include <gtest/gtest.h>

#include "mrmp/envs/problem.hpp"
#include "mrmp/validate.hpp"
#include "test_support.hpp"

namespace mrmp::viz {
namespace {

Problem corridor(EdgeCheck check = EdgeCheck::Midpoint) {
  GridSettings s;
  s.edge_check = check;
  return loadMovingAiProblem((testing::dataDir() / "corridor-1x6.map").string(),
                             (testing::dataDir() / "swap.scen").string(), 2, s);
}

Path walk(std::initializer_list<VertexId> vertices) {
  Path p;
  Timestep t = 0;
  for (VertexId v : vertices) p.push_back({v, t++});
  return p;
}

const Frame kFrame{0, 0, 6, 1, false};

TEST(ListConflicts, TwoAgentsWalkingThroughEachOther) {
  for (EdgeCheck check : {EdgeCheck::Midpoint, EdgeCheck::Swept}) {
    const Problem p = corridor(check);
    const Solution plan = {walk({0, 1, 2, 3, 4, 5}), walk({5, 4, 3, 2, 1, 0})};
    ASSERT_FALSE(validateSolution(p.instance, plan, *p.geometry, {check, true}).valid);
    const ConflictList c = listConflicts(p.instance, plan, *p.geometry, check, kFrame);
    ASSERT_EQ(c.episodes.size(), 1u);
    const ConflictEpisode& e = c.episodes[0];
    EXPECT_EQ(e.a, 0u);
    EXPECT_EQ(e.b, 1u);
    EXPECT_EQ(e.first_kind, ConflictKind::Motion);
    EXPECT_DOUBLE_EQ(e.t0, 2);
    EXPECT_DOUBLE_EQ(e.t1, 3);
    EXPECT_DOUBLE_EQ(e.where.x, 3.0);
    EXPECT_DOUBLE_EQ(e.where.y, 0.5);
    EXPECT_FALSE(c.truncated);
  }
}

TEST(ListConflicts, ConsecutiveTimesFormOneEpisodeAndLaterOnesAnother) {
  const Problem p = corridor();
  // Agent 1 runs onto agent 0's cell 2 at time 3, stays there over [3, 4], backs off to cell 3
  // (the footprints then only touch: no conflict) and comes back at time 6 to stay.
  const Solution plan = {walk({0, 1, 2, 2, 2, 2, 2, 2}), walk({5, 4, 3, 2, 2, 3, 2})};
  const ConflictList c = listConflicts(p.instance, plan, *p.geometry, EdgeCheck::Midpoint, kFrame);
  ASSERT_EQ(c.episodes.size(), 2u);
  EXPECT_EQ(c.episodes[0].first_kind, ConflictKind::Vertex);
  EXPECT_DOUBLE_EQ(c.episodes[0].t0, 3);
  EXPECT_DOUBLE_EQ(c.episodes[0].t1, 4);
  EXPECT_DOUBLE_EQ(c.episodes[0].where.x, 2.5);
  EXPECT_DOUBLE_EQ(c.episodes[1].t0, 6);
  EXPECT_DOUBLE_EQ(c.episodes[1].t1, 7);  // up to the horizon: the last step of agent 0
}

TEST(ListConflicts, NoneInAValidPlanAndAtMostTheLimit) {
  const Problem p = corridor();
  const Solution apart = {walk({0, 1}), walk({5, 4})};
  EXPECT_TRUE(
      listConflicts(p.instance, apart, *p.geometry, EdgeCheck::Midpoint, kFrame).episodes.empty());
  // Agent 0 steps onto agent 1's cell at times 3, 5 and 7: three episodes.
  const Solution bumping = {walk({0, 1, 2, 3, 2, 3, 2, 3, 2}), walk({5, 4, 3})};
  const ConflictList all =
      listConflicts(p.instance, bumping, *p.geometry, EdgeCheck::Midpoint, kFrame);
  ASSERT_EQ(all.episodes.size(), 3u);
  EXPECT_DOUBLE_EQ(all.episodes[2].t0, 7);
  EXPECT_DOUBLE_EQ(all.episodes[2].t1, 7);
  const ConflictList one =
      listConflicts(p.instance, bumping, *p.geometry, EdgeCheck::Midpoint, kFrame, 1);
  EXPECT_EQ(one.episodes.size(), 1u);
  EXPECT_TRUE(one.truncated);
}

}  // namespace
}  // namespace mrmp::viz
