// Target reasoning: the length constraint in the constraint table, space-time A* and the MDD
// under it, and CBS's target branches on an instance where an agent must pass through the goal
// of another that has already arrived. Random instances against vanilla CBS are in
// cbs_improvements_test.cpp.

#include <gtest/gtest.h>

#include <algorithm>

#include "corridor_roadmap.hpp"
#include "grid_instances.hpp"
#include "mrmp/constraint.hpp"
#include "mrmp/solvers/constraint_table.hpp"
#include "mrmp/solvers/distance_table.hpp"
#include "mrmp/solvers/mdd.hpp"
#include "mrmp/solvers/solver_registry.hpp"
#include "mrmp/solvers/space_time_astar.hpp"
#include "mrmp/validate.hpp"

namespace mrmp {
namespace {

using testing::gridProblem;
using testing::parseRows;

Roadmap corridor() { return testing::pocketCorridor(/*shortcut=*/false); }

TEST(TargetConstraintTable, LengthConstraintRaisesGoalFreeFromOnly) {
  const Roadmap r = corridor();
  ConstraintTable table(2);
  EXPECT_EQ(table.goalFreeFrom(), 0);
  table.requireArrivalAfter(4);
  EXPECT_EQ(table.goalFreeFrom(), 5);
  EXPECT_EQ(table.earliestArrival(), 5);
  EXPECT_GE(table.lastTime(), 4);  // searches merge times only after the bound
  // Nothing is forbidden: the goal may still be visited, and waited at, at and before t.
  for (Timestep t = 0; t <= 6; ++t) {
    EXPECT_FALSE(table.vertexForbidden(2, t)) << t;
    EXPECT_FALSE(table.waitForbidden(2, t)) << t;
  }
  EXPECT_TRUE(table.empty());
  // A lower bound does not lower it; a goal entry later raises it further.
  table.add(Constraint{0, ConstraintKind::Length, 2, 2, 1}, r);
  EXPECT_EQ(table.goalFreeFrom(), 5);
  table.forbidVertex(2, 7);
  EXPECT_EQ(table.goalFreeFrom(), 8);
  table.reset(2);
  table.add(Constraint{0, ConstraintKind::Length, 2, 2, 6}, r);
  EXPECT_EQ(table.goalFreeFrom(), 7);
  table.reset(2);
  EXPECT_EQ(table.goalFreeFrom(), 0);
  EXPECT_EQ(table.earliestArrival(), 0);
  // The avoid-resting kind needs the conflict model.
  EXPECT_THROW(table.add(Constraint{0, ConstraintKind::AvoidResting, 2, kNoVertex, 1, 1}, r),
               std::invalid_argument);
}

// The step before the arrival is a move into the goal, not a wait at it.
bool arrivesByAMove(const Path& p) {
  return p.size() < 2 || p[p.size() - 2].vertex != p.back().vertex;
}

TEST(TargetLowLevel, AStarArrivesAfterTheBoundAndMayPassTheGoalBefore) {
  const Roadmap r = corridor();
  const DistanceTable h(r, 2);
  SpaceTimeAStar astar;
  ConstraintTable table(2);
  table.requireArrivalAfter(4);
  // From 0: through the goal is the way anywhere, so the agent may be there before 5, but must
  // step off and come back (or arrive late): arrival 5, the last step a move.
  auto res = astar.search(r, 0, h, table, Termination{});
  ASSERT_EQ(res.status, LowLevelStatus::Found);
  EXPECT_EQ(arrivalTime(res.path), 5);
  EXPECT_TRUE(arrivesByAMove(res.path));
  // Starting at the goal: leave it and come back at 5 at the earliest.
  res = astar.search(r, 2, h, table, Termination{});
  ASSERT_EQ(res.status, LowLevelStatus::Found);
  EXPECT_EQ(arrivalTime(res.path), 5);
  EXPECT_TRUE(arrivesByAMove(res.path));
  EXPECT_EQ(res.path.front().vertex, 2u);
  // With a bound of 0 the agent at its goal is done.
  table.reset(2);
  table.requireArrivalAfter(-1);
  res = astar.search(r, 2, h, table, Termination{});
  ASSERT_EQ(res.status, LowLevelStatus::Found);
  EXPECT_EQ(arrivalTime(res.path), 0);
  // Passing the goal early is allowed: with the neighbours of the goal blocked late, the only
  // optimal way is to reach the goal early, wait in the pocket, and come back.
  table.reset(2);
  table.requireArrivalAfter(4);
  for (Timestep t = 2; t <= 10; ++t) {
    table.forbidVertex(1, t);
    table.forbidVertex(3, t);
  }
  res = astar.search(r, 0, h, table, Termination{});
  ASSERT_EQ(res.status, LowLevelStatus::Found);
  EXPECT_EQ(arrivalTime(res.path), 5);
  EXPECT_TRUE(arrivesByAMove(res.path));
  EXPECT_EQ(res.path[res.path.size() - 2].vertex, 5u);
  EXPECT_TRUE(std::find(res.path.begin(), res.path.end(), PathStep{2, 2}) != res.path.end());
}

TEST(TargetLowLevel, MddHasOnlyPathsArrivingAtTheBound) {
  const Roadmap r = corridor();
  const DistanceTable h(r, 2);
  ConstraintTable table(2);
  table.requireArrivalAfter(4);
  const Mdd mdd(r, 0, h, table, 5);
  ASSERT_FALSE(mdd.empty());
  // At time 4 the agent is next to the goal (1, 3 or the pocket 5), never at it.
  EXPECT_EQ(mdd.statesAt(4), 3u);
  for (const Mdd::Node& n : mdd.nodes()) {
    EXPECT_FALSE(n.vertex == 2 && n.time == 4);
  }
  // Not at the goal from 5 on before the bound.
  EXPECT_TRUE(Mdd(r, 0, h, table, 4).empty());
  // Without the bound the cost-2 MDD is a single path.
  table.reset(2);
  EXPECT_EQ(Mdd(r, 0, h, table, 2).statesAt(1), 1u);
}

SolveResult solveWith(const std::string& solver, const Problem& p, const ParamList& params = {}) {
  auto s = makeSolver(solver, params);
  Termination term = Termination::after(20);
  return s->solve(SolveInput{p.instance, *p.conflicts, term, nullptr});
}

TEST(TargetReasoning, AnAgentPassesThroughTheGoalOfOneThatHasArrived) {
  // Agent 0 steps from the pocket onto its goal in the corridor at time 1; agent 1 must pass
  // that cell at time 6. Vanilla CBS delays agent 1 one timestep per branch (each delay moves
  // the conflict one timestep on) before it settles on agent 0 waiting in the pocket; with
  // target reasoning the conflict is a target conflict: agent 1 cannot keep off agent 0's goal
  // from time 6 on, so only the branch "agent 0 arrives after 6" remains.
  const GridMap map = parseRows({"..........", "@@@@@@.@@@"});
  const Problem p = gridProblem(map, 1, {{6, 1, 6, 0}, {0, 0, 9, 0}});
  const SolveResult vanilla = solveWith("cbs", p);
  ASSERT_TRUE(vanilla.solved());
  const long long optimum = sumOfCosts(vanilla.solution);
  EXPECT_EQ(optimum, 9 + 7);
  for (const char* solver : {"cbs", "cbsh"}) {
    for (const char* low_level : {"astar", "sipp"}) {
      SCOPED_TRACE(std::string(solver) + " " + low_level);
      const SolveResult r =
          solveWith(solver, p, {{"target_reasoning", "true"}, {"low_level", low_level}});
      ASSERT_TRUE(r.solved()) << toString(r.status);
      EXPECT_EQ(sumOfCosts(r.solution), optimum);
      const ValidationResult valid = validateSolution(p.instance, r.solution, *p.geometry);
      EXPECT_TRUE(valid.valid) << valid.violation;
      // The root and its one child (the other branch has no path).
      EXPECT_EQ(r.stats.hl_generated, 2u);
      EXPECT_EQ(r.stats.hl_expanded, 2u);
      EXPECT_LT(r.stats.hl_generated, vanilla.stats.hl_generated);
    }
  }
}

TEST(TargetReasoning, AtResolutionTwoTheOtherAgentKeepsOffTheGoalsFootprint) {
  // At r = 2 the resting agent's footprint also covers the neighbouring vertices: agent 1 may
  // not end next to agent 0's goal either. Both settings solve at the vanilla cost, validly.
  const GridMap map = parseRows({".....", "@@.@@"});
  const Problem p = gridProblem(map, 2, {{2, 1, 2, 0}, {0, 0, 4, 0}});
  const SolveResult vanilla = solveWith("cbs", p);
  ASSERT_TRUE(vanilla.solved());
  for (const char* solver : {"cbs", "cbsh"}) {
    SCOPED_TRACE(solver);
    const SolveResult r = solveWith(solver, p, {{"target_reasoning", "true"}});
    ASSERT_TRUE(r.solved()) << toString(r.status);
    EXPECT_EQ(sumOfCosts(r.solution), sumOfCosts(vanilla.solution));
    const ValidationResult valid = validateSolution(p.instance, r.solution, *p.geometry);
    EXPECT_TRUE(valid.valid) << valid.violation;
    EXPECT_LE(r.stats.hl_generated, vanilla.stats.hl_generated);
  }
}

TEST(TargetReasoning, ParameterIsParsedAndListedOnlyWhenOn) {
  auto has = [](const ParamList& l, const std::string& k) {
    return std::any_of(l.begin(), l.end(), [&](const auto& kv) { return kv.first == k; });
  };
  EXPECT_FALSE(has(makeSolver("cbs")->params(), "target_reasoning"));
  EXPECT_FALSE(
      has(makeSolver("cbs", {{"target_reasoning", "false"}})->params(), "target_reasoning"));
  const ParamList on = makeSolver("cbs", {{"target_reasoning", "true"}})->params();
  EXPECT_TRUE(std::find(on.begin(), on.end(),
                        std::make_pair(std::string("target_reasoning"), std::string("true"))) !=
              on.end());
  EXPECT_THROW(makeSolver("cbs", {{"target_reasoning", "maybe"}}), InputError);
}

}  // namespace
}  // namespace mrmp
