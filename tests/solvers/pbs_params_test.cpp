// PBS's parameters: every value gives valid solutions on the solver-contract instances, each one
// changes the search, they are recorded, and CBSw/P does not take them.

#include <gtest/gtest.h>

#include <random>

#include "brute_force.hpp"
#include "grid_instances.hpp"
#include "mrmp/error.hpp"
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

// Every value of every PBS parameter added for issue 13, one list each.
const std::vector<ParamList> kVariants = {
    {{"conflict", "earliest"}, {"siblings", "eager"}},
    {{"conflict", "earliest"}, {"siblings", "lazy"}},
    {{"conflict", "newest"}, {"siblings", "eager"}},
    {{"conflict", "newest"}, {"siblings", "lazy"}},
    {{"conflict", "earliest"}, {"siblings", "cost"}},
    {{"conflict", "newest"}, {"siblings", "cost"}},
    {{"conflict", "newest"}, {"siblings", "lazy"}, {"low_level", "sipp"}},
    {{"siblings", "lazy"}, {"restart", "0"}},
    {{"siblings", "lazy"}, {"restart", "1"}},
    {{"siblings", "cost"}, {"restart", "1"}},
    {{"conflict", "earliest"}, {"siblings", "lazy"}, {"restart", "2"}},
};

std::string describe(const ParamList& params) {
  std::string s;
  for (const auto& [k, v] : params) s += k + "=" + v + " ";
  return s;
}

// Ten agents on every third cell of an empty 6 x 6 room, each going to the opposite cell
// (mirrored through the centre): every path crosses the middle.
Problem crossingRoom() {
  std::vector<Cells> cells;
  for (int a = 0; a < 10; ++a) {
    const int x = (a * 3) % 6, y = (a * 3) / 6;
    cells.push_back({x, y, 5 - x, 5 - y});
  }
  return gridProblem(GridMap(6, 6), 1, cells);
}

TEST(PbsParams, EveryValueSolvesThePassingBay) {
  const GridMap map = parseRows({"......", "@@.@@@"});
  const Problem p = gridProblem(map, 1, {{0, 0, 5, 0}, {5, 0, 0, 0}});
  for (const ParamList& params : kVariants) {
    SCOPED_TRACE(describe(params));
    const SolveResult r = solveWith("pbs", p, 10, params);
    ASSERT_TRUE(r.solved()) << toString(r.status);
    expectValid(p, r);
    EXPECT_GE(sumOfCosts(r.solution), 12);
  }
}

TEST(PbsParams, EveryValueIsValidOnRandomTinyInstances) {
  // The contract test's random instances, against the brute-force optimum.
  int solved = 0;
  forEachRandomTinyInstance(2024, [&](const Problem& p, int trial) {
    const auto optimum = testing::bruteForceOptimum(p.instance, *p.geometry);
    SCOPED_TRACE("trial " + std::to_string(trial));
    for (const ParamList& params : kVariants) {
      SCOPED_TRACE(describe(params));
      const SolveResult res = solveWith("pbs", p, optimum ? 20 : 1, params);
      if (!optimum) {
        EXPECT_FALSE(res.solved());
        continue;
      }
      if (!res.solved()) continue;
      ++solved;
      expectValid(p, res);
      EXPECT_GE(sumOfCosts(res.solution), *optimum);
    }
  });
  EXPECT_GE(solved, 40);
}

TEST(PbsParams, EveryValueIsValidOnACrossingRoom) {
  const Problem p = crossingRoom();
  for (const ParamList& params : kVariants) {
    SCOPED_TRACE(describe(params));
    const SolveResult r = solveWith("pbs", p, 20, params);
    ASSERT_TRUE(r.solved()) << toString(r.status);
    expectValid(p, r);
  }
}

TEST(PbsParams, ConflictChoiceChangesTheTree) {
  const Problem p = crossingRoom();
  for (const char* siblings : {"eager", "lazy", "cost"}) {
    SCOPED_TRACE(siblings);
    const SolveResult earliest =
        solveWith("pbs", p, 20, {{"conflict", "earliest"}, {"siblings", siblings}});
    const SolveResult newest =
        solveWith("pbs", p, 20, {{"conflict", "newest"}, {"siblings", siblings}});
    ASSERT_TRUE(earliest.solved());
    ASSERT_TRUE(newest.solved());
    EXPECT_TRUE(earliest.stats.hl_generated != newest.stats.hl_generated ||
                earliest.stats.ll_expanded != newest.stats.ll_expanded ||
                earliest.solution != newest.solution);
  }
}

TEST(PbsParams, LazySiblingsGenerateOneChildAtATime) {
  const Problem p = crossingRoom();
  const SolveResult eager = solveWith("pbs", p, 20, {{"siblings", "eager"}});
  const SolveResult lazy = solveWith("pbs", p, 20, {{"siblings", "lazy"}});
  ASSERT_TRUE(eager.solved());
  ASSERT_TRUE(lazy.solved());
  // Eager: two children per expansion but for pruned ones; lazy: one, and a sibling only when
  // the search comes back to it (every generated node but the last is expanded, or pruned).
  EXPECT_GT(eager.stats.hl_generated, eager.stats.hl_expanded + 1);
  EXPECT_LE(lazy.stats.hl_generated, lazy.stats.hl_expanded);
  EXPECT_NE(eager.stats.ll_expanded, lazy.stats.ll_expanded);
  // Cost makes Eager's choices with fewer children: the same solution, fewer nodes generated.
  const SolveResult cost = solveWith("pbs", p, 20, {{"siblings", "cost"}});
  ASSERT_TRUE(cost.solved());
  EXPECT_EQ(cost.solution, eager.solution);
  EXPECT_LT(cost.stats.hl_generated, eager.stats.hl_generated);
  EXPECT_LT(cost.stats.ll_expanded, eager.stats.ll_expanded);
}

TEST(PbsParams, RestartStartsOverWithEagerSiblings) {
  const Problem p = crossingRoom();
  const SolveResult lazy = solveWith("pbs", p, 20, {{"siblings", "lazy"}, {"restart", "0"}});
  const SolveResult eager = solveWith("pbs", p, 20, {{"siblings", "eager"}});
  ASSERT_TRUE(lazy.solved());
  ASSERT_TRUE(eager.solved());
  // The lazy dive takes more than ten expansions (one per agent), so restart = 1 starts over
  // after ten: the search then makes eager's choices from the root, so it ends with eager's
  // solution, having spent ten more expansions.
  ASSERT_GT(lazy.stats.hl_expanded, 10u);
  const SolveResult restarted = solveWith("pbs", p, 20, {{"siblings", "lazy"}, {"restart", "1"}});
  ASSERT_TRUE(restarted.solved());
  expectValid(p, restarted);
  EXPECT_EQ(restarted.solution, eager.solution);
  EXPECT_EQ(restarted.stats.hl_expanded, eager.stats.hl_expanded + 10);
  // A limit the dive stays below changes nothing.
  const std::string enough = std::to_string(lazy.stats.hl_expanded / 10 + 1);
  const SolveResult unchanged =
      solveWith("pbs", p, 20, {{"siblings", "lazy"}, {"restart", enough}});
  EXPECT_EQ(unchanged.solution, lazy.solution);
  EXPECT_EQ(unchanged.stats.hl_expanded, lazy.stats.hl_expanded);
}

TEST(PbsParams, DefaultsAreTheDocumentedValues) {
  const Problem p = crossingRoom();
  const SolveResult by_default = solveWith("pbs", p, 20);
  const SolveResult expl = solveWith(
      "pbs", p, 20,
      {{"conflict", "newest"}, {"siblings", "lazy"}, {"low_level", "auto"}, {"restart", "4"}});
  ASSERT_TRUE(by_default.solved());
  EXPECT_EQ(by_default.stats.hl_generated, expl.stats.hl_generated);
  EXPECT_EQ(by_default.stats.ll_expanded, expl.stats.ll_expanded);
  EXPECT_EQ(by_default.solution, expl.solution);
}

TEST(PbsParams, AreRecordedAndChecked) {
  auto has = [](const ParamList& list, const std::string& k, const std::string& v) {
    return std::find(list.begin(), list.end(), std::make_pair(k, v)) != list.end();
  };
  EXPECT_TRUE(has(makeSolver("pbs")->params(), "conflict", "newest"));
  EXPECT_TRUE(has(makeSolver("pbs")->params(), "siblings", "lazy"));
  EXPECT_TRUE(has(makeSolver("pbs")->params(), "restart", "4"));
  EXPECT_TRUE(has(makeSolver("pbs", {{"siblings", "eager"}})->params(), "siblings", "eager"));
  EXPECT_TRUE(has(makeSolver("pbs", {{"siblings", "cost"}})->params(), "siblings", "cost"));
  EXPECT_THROW(makeSolver("pbs", {{"siblings", "both"}}), InputError);
  EXPECT_TRUE(has(makeSolver("pbs", {{"restart", "7"}})->params(), "restart", "7"));
  for (const char* bad : {"-1", "x", "1.5", "1000001"}) {
    EXPECT_THROW(makeSolver("pbs", {{"restart", bad}}), InputError) << bad;
  }
  EXPECT_TRUE(has(makeSolver("pbs", {{"conflict", "earliest"}})->params(), "conflict", "earliest"));
  try {
    makeSolver("pbs", {{"conflict", "latest"}});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'conflict'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'latest'"), std::string::npos) << e.what();
  }
  // CBSw/P keeps its parameters (and the parameter text of its result rows).
  EXPECT_THROW(makeSolver("cbswp", {{"conflict", "newest"}}), InputError);
  EXPECT_THROW(makeSolver("cbswp", {{"siblings", "lazy"}}), InputError);
  EXPECT_THROW(makeSolver("cbswp", {{"restart", "4"}}), InputError);
  for (const auto& [k, v] : makeSolver("cbswp")->params()) {
    EXPECT_NE(k, "conflict");
    EXPECT_NE(k, "siblings");
    EXPECT_NE(k, "restart");
  }
}

}  // namespace
}  // namespace mrmp
