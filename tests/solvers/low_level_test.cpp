// Every solver with low_level=sipp: solutions checked by the independent validator; CBS's costs
// with SIPP equal its costs with space-time A* (both optimal); the parameter is read, checked
// and recorded.

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>

#include "mrmp/envs/problem.hpp"
#include "mrmp/error.hpp"
#include "mrmp/roadmaps/hybrid_grid_roadmap.hpp"
#include "mrmp/solvers/solver_registry.hpp"
#include "mrmp/solvers/space_time_astar.hpp"
#include "mrmp/validate.hpp"

namespace mrmp {
namespace {

const std::vector<std::string> kSolvers = {"cbs", "cbswp", "pbs", "pp"};

SolveResult solveWith(const std::string& solver, const Problem& p, const std::string& low_level) {
  auto s = makeSolver(solver, {{"low_level", low_level}});
  const Termination term = Termination::after(4);
  return s->solve(SolveInput{p.instance, *p.conflicts, term, nullptr});
}

// A random map of w x h cells with `agents` agents on distinct free cells; nullopt when a cell
// the scenario picked is not a roadmap vertex at this resolution.
std::optional<Problem> randomProblem(std::mt19937_64& rng, int w, int h, int r, int agents) {
  auto map = std::make_shared<GridMap>(w, h);
  std::vector<std::pair<int, int>> free;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      map->setBlocked(x, y, rng() % 100 < 12);
      if (!map->blocked(x, y)) free.emplace_back(x, y);
    }
  }
  if (int(free.size()) < 2 * agents) return std::nullopt;
  std::shuffle(free.begin(), free.end(), rng);
  GridSettings settings;
  settings.resolution = r;
  Scenario scen;
  scen.file = "random.scen";
  for (int a = 0; a < agents; ++a) {
    ScenarioEntry e;
    e.map_width = w;
    e.map_height = h;
    e.start_x = free[2 * a].first;
    e.start_y = free[2 * a].second;
    e.goal_x = free[2 * a + 1].first;
    e.goal_y = free[2 * a + 1].second;
    e.line = a + 2;
    scen.entries.push_back(e);
  }
  try {
    return buildGridProblem(buildGridSetting(*map, settings), scen, agents);
  } catch (const InputError&) {
    return std::nullopt;
  }
}

// Solves `p` with every solver on both low levels; checks validity and CBS's optimal costs.
// Returns the number of (solver, low level) runs that solved it.
int checkAll(const Problem& p, const std::string& label) {
  int solved = 0;
  long long cbs_cost[2] = {-1, -1};
  for (const std::string& solver : kSolvers) {
    for (int k = 0; k < 2; ++k) {
      const SolveResult res = solveWith(solver, p, k ? "sipp" : "astar");
      if (!res.solved()) continue;
      ++solved;
      const ValidationResult v = validateSolution(p.instance, res.solution, *p.geometry);
      EXPECT_TRUE(v.valid) << label << " " << solver << (k ? " sipp: " : " astar: ") << v.violation;
      if (solver == "cbs") cbs_cost[k] = sumOfCosts(res.solution);
    }
  }
  EXPECT_EQ(cbs_cost[0], cbs_cost[1]) << label << ": CBS with astar and with sipp";
  return solved;
}

TEST(LowLevel, EverySolverWithSippSolvesRandomGridInstancesValidly) {
  std::mt19937_64 rng(11);
  int instances = 0, solved = 0;
  for (int r : {1, 2, 4}) {
    for (int i = 0; i < (r == 4 ? 4 : 10); ++i) {
      const auto p = randomProblem(rng, r == 4 ? 6 : 8, r == 4 ? 6 : 8, r,
                                   r == 4   ? 3
                                   : r == 2 ? 4
                                            : 5);
      if (!p) continue;
      ++instances;
      solved += checkAll(*p, "r=" + std::to_string(r) + " instance " + std::to_string(i));
    }
  }
  EXPECT_GE(instances, 15);
  EXPECT_GE(solved, instances * 7);  // almost every run solves: the checks are not vacuous
}

TEST(LowLevel, EverySolverWithSippSolvesAPrmProblemWithLongEdges) {
  const Problem p = loadProblemFile(std::string(MRMP_SOURCE_DIR) + "/tests/data/wall-discs-4.yaml");
  ASSERT_GT(p.instance.roadmap(0).maxDuration(), 1);
  EXPECT_EQ(checkAll(p, "wall-discs-4"), 8);
}

// auto: A* on lattices of spacing >= 1 (MovingAI grids at r = 1), SIPP on finer lattices and on
// roadmaps without a lattice (PRMs).
TEST(LowLevel, AutoPicksAStarOnUnitLatticesAndSippElsewhere) {
  const GridMap map(3, 3);
  auto grid = [&](int r) {
    HybridGridParams params;
    params.resolution = r;
    return buildHybridGridRoadmap(map, params).roadmap;
  };
  EXPECT_EQ(resolveLowLevel(LowLevelKind::Auto, *grid(1)), LowLevelKind::AStar);
  EXPECT_EQ(resolveLowLevel(LowLevelKind::Auto, *grid(2)), LowLevelKind::Sipp);
  const Problem p = loadProblemFile(std::string(MRMP_SOURCE_DIR) + "/tests/data/wall-discs-4.yaml");
  ASSERT_FALSE(p.instance.roadmap(0).lattice().has_value());
  EXPECT_EQ(resolveLowLevel(LowLevelKind::Auto, p.instance.roadmap(0)), LowLevelKind::Sipp);
  for (LowLevelKind k : {LowLevelKind::AStar, LowLevelKind::Sipp}) {
    EXPECT_EQ(resolveLowLevel(k, *grid(1)), k);
    EXPECT_EQ(resolveLowLevel(k, p.instance.roadmap(0)), k);
  }
  // Every solver accepts it.
  for (const std::string& solver : kSolvers) {
    EXPECT_NO_THROW(makeSolver(solver, {{"low_level", "auto"}})) << solver;
  }
}

// A key given twice is an error naming it and both values, not a silent last (or first) one.
TEST(LowLevel, AParameterGivenTwiceIsAnError) {
  for (const std::string& solver : kSolvers) {
    try {
      makeSolver(solver,
                 {{"low_level", "sipp"}, {"ll_max_expansions", "5"}, {"low_level", "astar"}});
      ADD_FAILURE() << solver << " accepted low_level twice";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()),
                "solver " + solver + ": parameter 'low_level' given twice ('sipp' and 'astar')");
    }
  }
}

TEST(LowLevel, ParameterIsCheckedAndRecorded) {
  for (const std::string& solver : kSolvers) {
    try {
      makeSolver(solver, {{"low_level", "dijkstra"}});
      ADD_FAILURE() << solver << " accepted low_level=dijkstra";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("parameter 'low_level': expected astar, sipp or auto"),
                std::string::npos)
          << e.what();
    }
    const ParamList params = makeSolver(solver, {{"low_level", "sipp"}})->params();
    EXPECT_NE(std::find(params.begin(), params.end(), ParamList::value_type("low_level", "sipp")),
              params.end())
        << solver;
  }
  // PBS and PP run auto by default (chosen by measurement) and record it.
  for (const char* solver : {"pbs", "pp"}) {
    const ParamList params = makeSolver(solver)->params();
    EXPECT_NE(std::find(params.begin(), params.end(), ParamList::value_type("low_level", "auto")),
              params.end())
        << solver;
  }
  // CBS and CBSw/P keep the study's A* by default, and the parameter text they always had.
  for (const char* solver : {"cbs", "cbswp"}) {
    const ParamList params = makeSolver(solver)->params();
    for (const auto& [k, v] : params) EXPECT_NE(k, "low_level") << solver;
  }
}

}  // namespace
}  // namespace mrmp
