// Costs against the founding study's published per-instance results: CBS is optimal, so its sum
// of costs must equal the study's CBS cost exactly; CBSw/P can never be cheaper than that.

#include <gtest/gtest.h>

#include <map>

#include "mrmp/envs/problem.hpp"
#include "mrmp/experiments/report_data.hpp"
#include "mrmp/solvers/solver_registry.hpp"
#include "mrmp/validate.hpp"
#include "solve_check.hpp"
#include "test_support.hpp"

namespace mrmp {
namespace {

struct Row {
  std::string map;
  int r = 0, scenario = 0, agents = 0;
  std::string algorithm;
  double time = 0, cost = 0;
};

// The study's rows, read by the report's loader (algorithms as registry names: cbs, cbswp).
std::vector<Row> readSample(const std::filesystem::path& file) {
  std::vector<Row> rows;
  for (const ReportRecord& r : loadReportData(file.string()).records) {
    rows.push_back({r.map, r.resolution, std::stoi(r.unit), r.agents, r.solver, r.time_s,
                    r.cost.value_or(0.0)});
  }
  return rows;
}

// Grid settings by (map, resolution), built once each.
using Settings = std::map<std::pair<std::string, int>, std::shared_ptr<const ProblemSetting>>;

// Agents 1..agents of `scenario` on `map` at resolution r, the setting built once per (map, r).
Problem studyProblem(const std::filesystem::path& movingai, const std::string& map, int r,
                     int scenario, int agents, Settings& settings) {
  auto& setting = settings[{map, r}];
  if (!setting) {
    GridSettings s;
    s.resolution = r;
    setting = buildGridSetting(loadMovingAiMap((movingai / "maps" / (map + ".map")).string()), s);
  }
  const Scenario scen = loadMovingAiScenario(
      (movingai / "scen-random" / (map + "-random-" + std::to_string(scenario) + ".scen"))
          .string());
  return buildGridProblem(setting, scen, agents);
}

TEST(StudySample, CbsCostsEqualTheStudysAndCbswpNeverBeatsThem) {
  MRMP_REQUIRE_MOVINGAI(movingai);
  MRMP_REQUIRE_REFERENCE(reference);
  const auto rows = readSample(reference / "paper-results-sample.csv");
  ASSERT_GT(rows.size(), 1000u);
  // CBS optimum per instance, from the study.
  std::map<std::tuple<std::string, int, int, int>, double> cbs_cost;
  for (const Row& r : rows) {
    if (r.algorithm == "cbs") cbs_cost[{r.map, r.r, r.scenario, r.agents}] = r.cost;
  }
  // A deterministic spread of instances the study solved quickly, over maps and resolutions.
  std::map<std::tuple<std::string, int, std::string>, int> taken;
  Settings settings;
  int checked = 0;
  for (const Row& row : rows) {
    if (row.time > 2.0) continue;
    int& n = taken[{row.map, row.r, row.algorithm}];
    if (n >= 12) continue;
    const auto key = std::make_tuple(row.map, row.r, row.scenario, row.agents);
    if (row.algorithm == "cbswp" && !cbs_cost.count(key)) continue;
    ++n;
    const Problem p = studyProblem(movingai, row.map, row.r, row.scenario, row.agents, settings);
    auto solver = makeSolver(row.algorithm);
    Termination term = Termination::after(30);
    const SolveResult res = solver->solve(SolveInput{p.instance, *p.conflicts, term, nullptr});
    SCOPED_TRACE(row.map + " r=" + std::to_string(row.r) + " scen " + std::to_string(row.scenario) +
                 " k=" + std::to_string(row.agents) + " " + row.algorithm);
    ASSERT_TRUE(res.solved()) << toString(res.status);
    const ValidationResult v = validateSolution(p.instance, res.solution, *p.geometry);
    EXPECT_TRUE(v.valid) << v.violation;
    const double soc = double(sumOfCosts(res.solution)) / row.r;
    if (row.algorithm == "cbs") {
      EXPECT_DOUBLE_EQ(soc, row.cost);
    } else {
      EXPECT_GE(soc, cbs_cost.at(key));
    }
    ++checked;
  }
  EXPECT_GE(checked, 200);
}

// cbsh (every CBS improvement on) is optimal too: the study's CBS costs on a spread of its
// instances, at every resolution.
TEST(StudySample, CbshCostsEqualTheStudysCbsCosts) {
  MRMP_REQUIRE_MOVINGAI(movingai);
  MRMP_REQUIRE_REFERENCE(reference);
  const auto rows = readSample(reference / "paper-results-sample.csv");
  std::map<std::pair<std::string, int>, int> taken;
  Settings settings;
  int checked = 0;
  for (const Row& row : rows) {
    if (row.algorithm != "cbs" || row.time > 2.0) continue;
    int& n = taken[{row.map, row.r}];
    if (n >= 24) continue;
    ++n;
    const Problem p = studyProblem(movingai, row.map, row.r, row.scenario, row.agents, settings);
    SCOPED_TRACE(row.map + " r=" + std::to_string(row.r) + " scen " + std::to_string(row.scenario) +
                 " k=" + std::to_string(row.agents));
    const SolveResult res = testing::solveWith("cbsh", p, 30);
    ASSERT_TRUE(res.solved()) << toString(res.status);
    testing::expectValid(p, res);
    EXPECT_DOUBLE_EQ(double(sumOfCosts(res.solution)) / row.r, row.cost);
    ++checked;
  }
  EXPECT_GE(checked, 150);
}

// Instances whose constraint trees blow up when the low level breaks ties by exact occupancy
// only (at r >= 2 neighbouring robots collide, too) or lets root paths ignore each other:
// room-32-32-4 r = 2 needed over 28,000 CBS nodes that way, empty-16-16 r = 4 over 36,000
// CBSw/P nodes. With tie-breaking under the conflict model they take a few hundred at most.
TEST(StudySample, TieBreakingUnderTheConflictModelKeepsHardTreesSmall) {
  MRMP_REQUIRE_MOVINGAI(movingai);
  MRMP_REQUIRE_REFERENCE(reference);
  struct Case {
    std::string map;
    int r, scenario, agents;
    std::string solver;
  };
  const std::vector<Case> cases = {{"room-32-32-4", 2, 19, 4, "cbs"},
                                   {"empty-16-16", 4, 14, 16, "cbs"},
                                   {"random-32-32-10", 1, 20, 36, "cbs"},
                                   {"empty-16-16", 4, 7, 40, "cbswp"},
                                   {"random-32-32-10", 4, 19, 28, "cbswp"}};
  std::map<std::tuple<std::string, int, int, int>, double> cbs_cost;
  for (const Row& r : readSample(reference / "paper-results-sample.csv")) {
    if (r.algorithm == "cbs") cbs_cost[{r.map, r.r, r.scenario, r.agents}] = r.cost;
  }
  Settings settings;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.map + " r=" + std::to_string(c.r) + " scen " + std::to_string(c.scenario) +
                 " k=" + std::to_string(c.agents) + " " + c.solver);
    const Problem p = studyProblem(movingai, c.map, c.r, c.scenario, c.agents, settings);
    Termination term = Termination::after(120);
    term.setNodeLimit(2000);
    const SolveResult res =
        makeSolver(c.solver)->solve(SolveInput{p.instance, *p.conflicts, term, nullptr});
    ASSERT_TRUE(res.solved()) << toString(res.status) << " after " << res.stats.hl_expanded;
    const ValidationResult v = validateSolution(p.instance, res.solution, *p.geometry);
    EXPECT_TRUE(v.valid) << v.violation;
    const double soc = double(sumOfCosts(res.solution)) / c.r;
    const auto key = std::make_tuple(c.map, c.r, c.scenario, c.agents);
    if (c.solver == "cbs") {
      EXPECT_DOUBLE_EQ(soc, cbs_cost.at(key));
    } else if (cbs_cost.count(key)) {
      EXPECT_GE(soc, cbs_cost.at(key));
    }
  }
}

}  // namespace
}  // namespace mrmp
