// Every registered solver on the same instances: every returned solution is validated
// independently; optimal solvers match an independent brute-force optimum; the others never beat
// it.

#include <gtest/gtest.h>

#include <random>

#include "brute_force.hpp"
#include "grid_instances.hpp"
#include "mrmp/envs/lattice_conflict_checker.hpp"
#include "mrmp/envs/problem.hpp"
#include "mrmp/error.hpp"
#include "mrmp/solvers/cbs_solver.hpp"
#include "mrmp/solvers/solver_registry.hpp"
#include "mrmp/validate.hpp"
#include "solve_check.hpp"

namespace mrmp {
namespace {

using testing::Cells;
using testing::expectValid;
using testing::forEachRandomTinyInstance;
using testing::gridProblem;
using testing::parseRows;
using testing::solveWith;

TEST(SolverContract, PassingBayHasKnownOptimum) {
  // A corridor with one side pocket: one agent must step aside, two extra moves.
  const GridMap map = parseRows({"......", "@@.@@@"});
  const Problem p = gridProblem(map, 1, {{0, 0, 5, 0}, {5, 0, 0, 0}});
  for (const auto& name : solverNames()) {
    SCOPED_TRACE(name);
    const SolveResult r = solveWith(name, p, 10);
    if (name == "cbs" || name == "cbsh" || name == "cbswp" || name == "pbs") {
      ASSERT_TRUE(r.solved()) << toString(r.status);
    }
    if (!r.solved()) continue;
    expectValid(p, r);
    if (name == "cbs" || name == "cbsh") {
      EXPECT_EQ(sumOfCosts(r.solution), 12);
    } else {
      EXPECT_GE(sumOfCosts(r.solution), 12);
    }
  }
}

TEST(SolverContract, AgreesWithBruteForceOnRandomTinyInstances) {
  int compared = 0;
  forEachRandomTinyInstance(2024, [&](const Problem& p, int trial) {
    const auto optimum = testing::bruteForceOptimum(p.instance, *p.geometry);
    SCOPED_TRACE("trial " + std::to_string(trial));
    for (const auto& name : solverNames()) {
      SCOPED_TRACE(name);
      const SolveResult res = solveWith(name, p, optimum ? 20 : 1);
      if (!optimum) {
        EXPECT_FALSE(res.solved());
        continue;
      }
      if (name == "cbs" || name == "cbsh") {
        ASSERT_TRUE(res.solved()) << toString(res.status);
        EXPECT_EQ(sumOfCosts(res.solution), *optimum);
        // Neither tie-breaking nor the improvements (each alone; wdg also with prioritisation
        // and bypass) change the optimum.
        for (const ParamList& params : std::vector<ParamList>{
                 {{"ll_cat", "false"}, {"hl_conflict_ties", "false"}},
                 {{"prioritize_conflicts", "true"}},
                 {{"bypass", "true"}},
                 {{"heuristic", "cg"}},
                 {{"heuristic", "dg"}, {"ll_cat", "false"}},
                 {{"heuristic", "wdg"}},
                 {{"heuristic", "wdg"}, {"prioritize_conflicts", "true"}, {"bypass", "true"}}}) {
          SCOPED_TRACE(params.front().first + "=" + params.front().second);
          const SolveResult plain = solveWith(name, p, 20, params);
          ASSERT_TRUE(plain.solved()) << toString(plain.status);
          expectValid(p, plain);
          EXPECT_EQ(sumOfCosts(plain.solution), *optimum);
        }
      }
      if (res.solved()) {
        expectValid(p, res);
        EXPECT_GE(sumOfCosts(res.solution), *optimum);
      }
    }
    ++compared;
  });
  EXPECT_GE(compared, 20);
}

TEST(SolverContract, ResolutionFourNeighboursMustKeepApart) {
  // At r = 4 agents a quarter cell apart conflict: a 3x1 corridor with agents at both ends that
  // want to swap has no solution at all (they cannot pass within one cell's width).
  const GridMap map(3, 1);
  const Problem p = gridProblem(map, 4, {{0, 0, 2, 0}, {2, 0, 0, 0}});
  EXPECT_FALSE(testing::bruteForceOptimum(p.instance, *p.geometry));
  // PP cannot prove that: it has tried its orders, nothing more.
  EXPECT_EQ(solveWith("pp", p, 5).status, SolveStatus::Exhausted);
  const SolveResult cbs = solveWith("cbs", p, 0.5);
  EXPECT_EQ(cbs.status, SolveStatus::Timeout);
  // Moving in the same direction, one cell apart, is fine.
  const Problem q = gridProblem(GridMap(4, 1), 4, {{1, 0, 3, 0}, {0, 0, 2, 0}});
  const auto opt = testing::bruteForceOptimum(q.instance, *q.geometry);
  ASSERT_TRUE(opt);
  EXPECT_EQ(*opt, 16);  // 2 cells each, 4 timesteps per cell
  for (const auto& name : solverNames()) {
    const SolveResult r = solveWith(name, q, 5);
    ASSERT_TRUE(r.solved()) << name;
    expectValid(q, r);
    EXPECT_EQ(sumOfCosts(r.solution), 16) << name;
  }
}

TEST(SolverContract, IncompleteSolversReportExhaustedWhereCbsSolves) {
  // A 3-cell corridor with a pocket under its middle; the agents swap ends. Whichever agent
  // goes first takes the straight path and the other can neither pass it nor reach the pocket
  // in time, so no total priority order has a solution; CBS lets one agent wait in the pocket.
  const GridMap map = parseRows({"...", "@.@"});
  const Problem p = gridProblem(map, 1, {{0, 0, 2, 0}, {2, 0, 0, 0}});
  const auto optimum = testing::bruteForceOptimum(p.instance, *p.geometry);
  ASSERT_TRUE(optimum);
  const SolveResult cbs = solveWith("cbs", p, 10);
  ASSERT_TRUE(cbs.solved()) << toString(cbs.status);
  expectValid(p, cbs);
  EXPECT_EQ(sumOfCosts(cbs.solution), *optimum);
  for (const char* name : {"cbswp", "pbs", "pp"}) {
    const SolveResult r = solveWith(name, p, 10);
    EXPECT_EQ(r.status, SolveStatus::Exhausted) << name << ": " << toString(r.status);
    EXPECT_STREQ(toString(r.status), "exhausted");
  }
  const SolveResult pp = solveWith("pp", p, 10, {{"restarts", "20"}});
  EXPECT_EQ(pp.status, SolveStatus::Exhausted);
}

TEST(SolverContract, CbsCutByTheExpansionLimitIsExhaustedNotInfeasible) {
  // The corridor swap has no solution, but with an expansion limit CBS's low level gives up
  // rather than proving a branch empty: what remains is no proof. With 3 expansions the root's
  // search fails; with 10 the root is planned and every branch below it is cut.
  const Problem p = gridProblem(GridMap(6, 1), 1, {{0, 0, 5, 0}, {5, 0, 0, 0}});
  const SolveResult at_root = solveWith("cbs", p, 10, {{"ll_max_expansions", "3"}});
  EXPECT_EQ(at_root.status, SolveStatus::Exhausted) << toString(at_root.status);
  EXPECT_EQ(at_root.stats.hl_expanded, 0u);
  const SolveResult below = solveWith("cbs", p, 10, {{"ll_max_expansions", "10"}});
  EXPECT_EQ(below.status, SolveStatus::Exhausted) << toString(below.status);
  EXPECT_GE(below.stats.hl_expanded, 1u);
  for (const char* name : {"cbswp", "pbs"}) {
    EXPECT_EQ(solveWith(name, p, 10, {{"ll_max_expansions", "3"}}).status, SolveStatus::Exhausted)
        << name;
  }
}

TEST(SolverContract, UnreachableGoalIsInfeasibleBeforeSearch) {
  // Built by hand: the grid problem loader rejects such instances itself.
  HybridGridParams params;
  auto grid = buildHybridGridRoadmap(parseRows({"..@.."}), params);
  Instance inst;
  inst.agents = {Agent{grid.roadmap, grid.cellVertex(0, 0), grid.cellVertex(4, 0), ""}};
  const auto body = std::make_shared<const RobotBody>(RobotBody::square());
  LatticeConflictChecker checker(inst, {body});
  for (const auto& name : solverNames()) {
    auto s = makeSolver(name);
    Termination term = Termination::after(5);
    const SolveResult r = s->solve(SolveInput{inst, checker, term, nullptr});
    EXPECT_EQ(r.status, SolveStatus::Infeasible) << name;
    EXPECT_LT(r.stats.runtime_s, 1.0) << name;
  }
}

TEST(SolverContract, NodeLimitAndStopFlagEndTheSearch) {
  const GridMap map(3, 1);
  const Problem p = gridProblem(map, 1, {{0, 0, 2, 0}, {2, 0, 0, 0}});  // no solution
  for (const auto& name : {"cbs", "cbsh", "cbswp", "pbs"}) {
    auto s = makeSolver(name);
    Termination limit;
    limit.setNodeLimit(50);
    const SolveResult r = s->solve(SolveInput{p.instance, *p.conflicts, limit, nullptr});
    // CBS is complete: only it may prove infeasibility; the priority searches may exhaust.
    EXPECT_TRUE(r.status == SolveStatus::NodeLimit ||
                r.status == (std::string(name) == "cbs" || std::string(name) == "cbsh"
                                 ? SolveStatus::Infeasible
                                 : SolveStatus::Exhausted))
        << name << ": " << toString(r.status);
    EXPECT_LE(r.stats.hl_expanded, 50u) << name;
    std::atomic<bool> stop{true};
    Termination stopped;
    stopped.setStopFlag(&stop);
    EXPECT_EQ(s->solve(SolveInput{p.instance, *p.conflicts, stopped, nullptr}).status,
              SolveStatus::Interrupted)
        << name;
  }
}

TEST(SolverContract, ParametersAreCheckedAndRecorded) {
  EXPECT_THROW(makeSolver("nope"), InputError);
  EXPECT_THROW(makeSolver("cbs", {{"bogus", "1"}}), InputError);
  EXPECT_THROW(makeSolver("pp", {{"restarts", "-3"}}), InputError);
  // Booleans: true/false, 1/0, yes/no, on/off in any case; the message lists them.
  for (const char* on : {"true", "1", "YES", "On"}) {
    EXPECT_EQ(CbsSolver::Params::fromList({{"bypass", on}}).bypass, true) << on;
  }
  for (const char* off : {"False", "0", "no", "OFF"}) {
    EXPECT_EQ(CbsSolver::Params::fromList({{"ll_cat", off}}).avoidance_table, false) << off;
  }
  try {
    makeSolver("cbs", {{"bypass", "maybe"}});
    ADD_FAILURE() << "bypass=maybe accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("parameter 'bypass': expected true or false (or 1/0, "
                                         "yes/no, on/off), got 'maybe'"),
              std::string::npos)
        << e.what();
  }
  auto pp = makeSolver("pp", {{"restarts", "4"}, {"seed", "9"}});
  const ParamList params = pp->params();
  EXPECT_NE(std::find(params.begin(), params.end(),
                      std::make_pair(std::string("restarts"), std::string("4"))),
            params.end());
  EXPECT_NE(std::find(params.begin(), params.end(),
                      std::make_pair(std::string("seed"), std::string("9"))),
            params.end());
}

}  // namespace
}  // namespace mrmp
