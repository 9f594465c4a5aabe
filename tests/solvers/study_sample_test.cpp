// Costs against the founding study's published per-instance results: CBS is optimal, so its sum
// of costs must equal the study's CBS cost exactly; CBSw/P can never be cheaper than that.

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include "envs/grid_problem.hpp"
#include "mrmp/validate.hpp"
#include "solvers/solver_registry.hpp"
#include "test_support.hpp"

namespace mrmp {
namespace {

struct Row {
  std::string map;
  int r = 0, scenario = 0, agents = 0;
  std::string algorithm;
  double time = 0, cost = 0;
};

std::vector<Row> readSample(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::vector<std::string> f;
    std::string x;
    while (std::getline(ss, x, ',')) f.push_back(x);
    if (f.size() < 7) continue;
    rows.push_back({f[0], std::stoi(f[1]), std::stoi(f[2]), std::stoi(f[4]), f[3], std::stod(f[5]),
                    std::stod(f[6])});
  }
  return rows;
}

TEST(StudySample, CbsCostsEqualTheStudysAndCbswpNeverBeatsThem) {
  MRMP_REQUIRE_MOVINGAI(movingai);
  MRMP_REQUIRE_REFERENCE(reference);
  const auto rows = readSample(reference / "paper-results-sample.csv");
  ASSERT_GT(rows.size(), 1000u);
  // CBS optimum per instance, from the study.
  std::map<std::tuple<std::string, int, int, int>, double> cbs_cost;
  for (const Row& r : rows) {
    if (r.algorithm == "CBS") cbs_cost[{r.map, r.r, r.scenario, r.agents}] = r.cost;
  }
  // A deterministic spread of instances the study solved quickly, over maps and resolutions.
  std::map<std::tuple<std::string, int, std::string>, int> taken;
  std::map<std::pair<std::string, int>, std::shared_ptr<const GridSetting>> settings;
  int checked = 0;
  for (const Row& row : rows) {
    if (row.time > 2.0) continue;
    int& n = taken[{row.map, row.r, row.algorithm}];
    if (n >= 12) continue;
    const auto key = std::make_tuple(row.map, row.r, row.scenario, row.agents);
    if (row.algorithm == "PBS" && !cbs_cost.count(key)) continue;
    ++n;
    auto& setting = settings[{row.map, row.r}];
    if (!setting) {
      GridSettings s;
      s.resolution = row.r;
      setting = std::make_shared<const GridSetting>(
          loadMovingAiMap((movingai / "maps" / (row.map + ".map")).string()), s);
    }
    const Scenario scen = loadMovingAiScenario(
        (movingai / "scen-random" / (row.map + "-random-" + std::to_string(row.scenario) + ".scen"))
            .string());
    const GridProblem p = makeGridProblem(setting, scen, row.agents);
    auto solver = makeSolver(row.algorithm == "CBS" ? "cbs" : "cbswp");
    Termination term = Termination::after(30);
    const SolveResult res = solver->solve(SolveInput{p.instance, *p.conflicts, term, nullptr});
    SCOPED_TRACE(row.map + " r=" + std::to_string(row.r) + " scen " + std::to_string(row.scenario) +
                 " k=" + std::to_string(row.agents) + " " + row.algorithm);
    ASSERT_TRUE(res.solved()) << toString(res.status);
    const ValidationResult v = validateSolution(p.instance, res.solution, *p.geometry);
    EXPECT_TRUE(v.valid) << v.violation;
    const double soc = double(sumOfCosts(res.solution)) / row.r;
    if (row.algorithm == "CBS") {
      EXPECT_DOUBLE_EQ(soc, row.cost);
    } else {
      EXPECT_GE(soc, cbs_cost.at(key));
    }
    ++checked;
  }
  EXPECT_GE(checked, 200);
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
    if (r.algorithm == "CBS") cbs_cost[{r.map, r.r, r.scenario, r.agents}] = r.cost;
  }
  for (const Case& c : cases) {
    SCOPED_TRACE(c.map + " r=" + std::to_string(c.r) + " scen " + std::to_string(c.scenario) +
                 " k=" + std::to_string(c.agents) + " " + c.solver);
    GridSettings s;
    s.resolution = c.r;
    auto setting = std::make_shared<const GridSetting>(
        loadMovingAiMap((movingai / "maps" / (c.map + ".map")).string()), s);
    const Scenario scen = loadMovingAiScenario(
        (movingai / "scen-random" / (c.map + "-random-" + std::to_string(c.scenario) + ".scen"))
            .string());
    const GridProblem p = makeGridProblem(setting, scen, c.agents);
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
