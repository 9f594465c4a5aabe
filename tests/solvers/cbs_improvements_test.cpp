// CBS's improvements (conflict prioritisation, bypass, CG/DG/WDG heuristics, target reasoning)
// and "cbsh": optimal costs equal to vanilla CBS on random instances of every representation
// (grids at r = 1, 2 and 4, a PRM with edges of several timesteps), solutions checked by the
// independent validator, fewer constraint-tree nodes where the improvements must help, and the
// vertex cover.

#include <gtest/gtest.h>

#include <filesystem>
#include <limits>
#include <numeric>
#include <random>

#include "cbs_option_checks.hpp"
#include "grid_instances.hpp"
#include "mrmp/envs/problem.hpp"
#include "mrmp/error.hpp"
#include "mrmp/solvers/cbs_heuristic.hpp"
#include "mrmp/solvers/solver_registry.hpp"
#include "mrmp/validate.hpp"

namespace mrmp {
namespace {

namespace fs = std::filesystem;
using testing::Cells;
using testing::gridProblem;
using testing::parseRows;

// Discs on a PRM of a small map (R2, edges of 1 to 3 timesteps).
Problem prmProblem(const GridMap& map, const std::vector<Cells>& agents, std::uint64_t seed) {
  ProblemSpec spec;
  spec.name = "prm";
  spec.workspace.map = std::make_shared<const GridMap>(map);
  spec.workspace.map_file = "test.map";
  spec.rotation = false;
  spec.roadmap.kind = RoadmapKind::Prm;
  spec.roadmap.vertices = 40;
  spec.roadmap.k = 6;
  spec.roadmap.seed = seed;
  spec.roadmap.speed = 0.6;
  for (const Cells& c : agents) {
    AgentSpec a;
    a.name = "r" + std::to_string(spec.agents.size());
    a.robot.urdf = (fs::path(MRMP_SOURCE_DIR) / "robots/models/disc.urdf").string();
    a.start = {c.sx + 0.5, c.sy + 0.5};
    a.goal = {c.gx + 0.5, c.gy + 0.5};
    spec.agents.push_back(a);
  }
  return buildProblem(spec);
}

SolveResult solveWith(const std::string& solver, const Problem& p, const ParamList& params = {},
                      double seconds = 20) {
  auto s = makeSolver(solver, params);
  Termination term = Termination::after(seconds);
  return s->solve(SolveInput{p.instance, *p.conflicts, term, nullptr});
}

// Every option alone, the combinations, and cbsh (prioritize_conflicts, bypass, wdg, target,
// corridor and rectangle reasoning, disjoint splitting) with each of its reasonings off.
using testing::SolverVariant;
std::vector<SolverVariant> variants() {
  return {{"cbs", {{"prioritize_conflicts", "true"}}},
          {"cbs", {{"bypass", "true"}}},
          {"cbs", {{"heuristic", "cg"}}},
          {"cbs", {{"heuristic", "dg"}}},
          {"cbs", {{"prioritize_conflicts", "true"}, {"bypass", "true"}}},
          {"cbs", {{"prioritize_conflicts", "true"}, {"heuristic", "cg"}}},
          {"cbs", {{"bypass", "true"}, {"heuristic", "dg"}}},
          {"cbs", {{"prioritize_conflicts", "true"}, {"bypass", "true"}, {"heuristic", "cg"}}},
          {"cbs", {{"heuristic", "wdg"}}},
          {"cbs", {{"prioritize_conflicts", "true"}, {"bypass", "true"}, {"heuristic", "dg"}}},
          {"cbsh", {}},
          {"cbs", {{"target_reasoning", "true"}}},
          {"cbs", {{"target_reasoning", "true"}, {"low_level", "sipp"}}},
          {"cbs", {{"target_reasoning", "true"}, {"prioritize_conflicts", "true"}}},
          {"cbs", {{"target_reasoning", "true"}, {"bypass", "true"}, {"heuristic", "cg"}}},
          {"cbsh", {{"target_reasoning", "false"}}},
          {"cbsh", {{"wdg_nodes", "1"}}},
          {"cbsh", {{"wdg_nodes", "64"}}},
          {"cbs", {{"corridor_reasoning", "true"}}},
          {"cbs", {{"corridor_reasoning", "true"}, {"low_level", "sipp"}}},
          {"cbs", {{"corridor_reasoning", "true"}, {"target_reasoning", "true"}}},
          {"cbsh", {{"corridor_reasoning", "false"}}},
          {"cbs", {{"disjoint_splitting", "true"}}},
          {"cbs", {{"disjoint_splitting", "true"}, {"prioritize_conflicts", "true"}}},
          {"cbs", {{"disjoint_splitting", "true"}, {"target_reasoning", "true"}}},
          {"cbsh", {{"disjoint_splitting", "false"}}},
          {"cbs", {{"rectangle_reasoning", "true"}}},
          {"cbs", {{"rectangle_reasoning", "true"}, {"prioritize_conflicts", "true"}}},
          {"cbs", {{"rectangle_reasoning", "true"}, {"heuristic", "wdg"}}},
          {"cbsh", {{"rectangle_reasoning", "false"}}}};
}

// Random instances: every variant solves what vanilla CBS solves, at its cost, validly.
// Returns the number of instances compared.
template <class Make>
int compareOnRandomInstances(std::uint64_t seed, int trials, int w, int h, int obstacles,
                             int agents, Make make) {
  return testing::compareWithVanilla(seed, trials,
                                     [&](int) {
                                       return testing::RandomGrid{w, h, obstacles, agents};
                                     },
                                     make, variants(), {});
}

TEST(CbsImprovements, OptimalOnRandomGridsAtResolutionOne) {
  const int compared = compareOnRandomInstances(
      11, 40, 6, 5, 6, 5,
      [](const GridMap& m, const std::vector<Cells>& c, int) { return gridProblem(m, 1, c); });
  EXPECT_GE(compared, 25);
}

TEST(CbsImprovements, OptimalOnRandomGridsAtResolutionTwo) {
  // At r = 2 agents conflict on different vertices whose footprints overlap.
  const int compared = compareOnRandomInstances(
      12, 30, 4, 4, 2, 3,
      [](const GridMap& m, const std::vector<Cells>& c, int) { return gridProblem(m, 2, c); });
  EXPECT_GE(compared, 15);
}

TEST(CbsImprovements, OptimalOnRandomGridsAtResolutionFour) {
  // At r = 4 an agent's footprint covers several vertices around it, so a resting agent blocks
  // a neighbourhood of its goal (target reasoning's second branch forbids all of it).
  const int compared = compareOnRandomInstances(
      14, 20, 4, 3, 1, 3,
      [](const GridMap& m, const std::vector<Cells>& c, int) { return gridProblem(m, 4, c); });
  EXPECT_GE(compared, 8);
}

TEST(CbsImprovements, OptimalOnASmallPrmWithLongEdges) {
  const int compared = compareOnRandomInstances(
      13, 16, 6, 6, 4, 4, [](const GridMap& m, const std::vector<Cells>& c, int trial) {
        return prmProblem(m, c, std::uint64_t(trial) + 1);
      });
  EXPECT_GE(compared, 6);
}

TEST(CbsImprovements, HeuristicsSeeDisjointCardinalConflictsAtTheRoot) {
  // Two crossings of one-cell corridors, two agents each, both at the centre at time 1: two
  // cardinal conflicts, each costing one timestep. CG and DG give the root h = 2, so the
  // expansion of the second child of cost + 1 is saved.
  const GridMap map = parseRows({"@.@@@.@", "...@...", "@.@@@.@"});
  const Problem p = gridProblem(map, 1, {{0, 1, 2, 1}, {1, 0, 1, 2}, {4, 1, 6, 1}, {5, 0, 5, 2}});
  const SolveResult vanilla = solveWith("cbs", p);
  ASSERT_TRUE(vanilla.solved());
  EXPECT_EQ(sumOfCosts(vanilla.solution), 10);
  EXPECT_EQ(vanilla.stats.hl_expanded, 4u);
  for (const SolverVariant& v : variants()) {
    SCOPED_TRACE(testing::describe(v));
    const SolveResult r = solveWith(v.solver, p, v.params);
    ASSERT_TRUE(r.solved());
    EXPECT_EQ(sumOfCosts(r.solution), 10);
    EXPECT_LE(r.stats.hl_expanded, vanilla.stats.hl_expanded);
  }
  for (const char* h : {"cg", "dg", "wdg"}) {
    EXPECT_EQ(solveWith("cbs", p, {{"heuristic", h}}).stats.hl_expanded, 3u) << h;
  }
  EXPECT_EQ(solveWith("cbsh", p).stats.hl_expanded, 3u);
}

TEST(CbsImprovements, CardinalConflictsFirstSaveNodes) {
  // Left: two agents crossing a 3x3 room diagonally meet at its centre at time 2 (non-cardinal:
  // either may take another shortest path). Right: two agents meet at time 3 at the crossing of
  // two corridors (cardinal). Splitting on the earlier conflict first needs a node more. The
  // low level's avoidance table is off: with it the root's paths avoid the first conflict.
  const GridMap map = parseRows({"...@@@@.@@@", "...@@@@.@@@", "...@@@@.@@@", "@@@@.......",
                                 "@@@@@@@.@@@", "@@@@@@@.@@@", "@@@@@@@.@@@"});
  const Problem p = gridProblem(map, 1, {{0, 0, 2, 2}, {2, 0, 0, 2}, {4, 3, 10, 3}, {7, 0, 7, 6}});
  const SolveResult vanilla = solveWith("cbs", p, {{"ll_cat", "false"}});
  const SolveResult first =
      solveWith("cbs", p, {{"ll_cat", "false"}, {"prioritize_conflicts", "true"}});
  ASSERT_TRUE(vanilla.solved());
  ASSERT_TRUE(first.solved());
  EXPECT_EQ(sumOfCosts(vanilla.solution), 21);
  EXPECT_EQ(sumOfCosts(first.solution), 21);
  EXPECT_EQ(vanilla.stats.hl_expanded, 4u);
  EXPECT_EQ(first.stats.hl_expanded, 3u);
}

TEST(CbsImprovements, WeightedDependenciesSaveNodesInACorridor) {
  // Two agents meet head-on in a corridor with one siding: one of them must step aside and wait,
  // which costs more than the one timestep a dependency counts. The two-agent CBS of the WDG
  // finds the whole rise at the root, so WDG expands fewer nodes than DG.
  const GridMap map = parseRows({"@@@.@@@", "......."});
  const Problem p = gridProblem(map, 1, {{0, 1, 6, 1}, {6, 1, 0, 1}});
  const SolveResult vanilla = solveWith("cbs", p);
  ASSERT_TRUE(vanilla.solved());
  for (const bool improved : {false, true}) {
    SCOPED_TRACE(improved ? "prioritize_conflicts, bypass" : "alone");
    ParamList dg{{"heuristic", "dg"}}, wdg{{"heuristic", "wdg"}};
    if (improved) {
      for (ParamList* l : {&dg, &wdg}) {
        l->emplace_back("prioritize_conflicts", "true");
        l->emplace_back("bypass", "true");
      }
    }
    const SolveResult with_dg = solveWith("cbs", p, dg);
    const SolveResult with_wdg = solveWith("cbs", p, wdg);
    ASSERT_TRUE(with_dg.solved());
    ASSERT_TRUE(with_wdg.solved());
    EXPECT_EQ(sumOfCosts(with_dg.solution), sumOfCosts(vanilla.solution));
    EXPECT_EQ(sumOfCosts(with_wdg.solution), sumOfCosts(vanilla.solution));
    EXPECT_LT(with_wdg.stats.hl_expanded, with_dg.stats.hl_expanded);
  }
}

TEST(CbsImprovements, WdgPairBudgetIsUsedAndKeepsTheCost) {
  // In the corridor the pair's rise is found only by its two-agent CBS: with one node per pair
  // every weight is 1 (as dg's), so the budget shows in the node count, never in the cost.
  const GridMap map = parseRows({"@@@.@@@", "......."});
  const Problem p = gridProblem(map, 1, {{0, 1, 6, 1}, {6, 1, 0, 1}});
  const SolveResult vanilla = solveWith("cbs", p);
  const SolveResult dg = solveWith("cbs", p, {{"heuristic", "dg"}});
  const SolveResult one = solveWith("cbs", p, {{"heuristic", "wdg"}, {"wdg_nodes", "1"}});
  const SolveResult many = solveWith("cbs", p, {{"heuristic", "wdg"}, {"wdg_nodes", "64"}});
  const SolveResult dflt = solveWith("cbs", p, {{"heuristic", "wdg"}});
  for (const SolveResult* r : {&vanilla, &dg, &one, &many, &dflt}) {
    ASSERT_TRUE(r->solved());
    EXPECT_EQ(sumOfCosts(r->solution), sumOfCosts(vanilla.solution));
  }
  EXPECT_EQ(one.stats.hl_expanded, dg.stats.hl_expanded);
  EXPECT_LT(many.stats.hl_expanded, one.stats.hl_expanded);
  EXPECT_EQ(dflt.stats.hl_expanded, many.stats.hl_expanded);
}

TEST(CbsImprovements, ParametersAreParsedAndRecorded) {
  auto plain = makeSolver("cbs");
  // Off by default, and then not listed: vanilla CBS keeps its parameter text.
  const ParamList base = plain->params();
  for (const auto& [k, v] : base) {
    EXPECT_TRUE(k != "prioritize_conflicts" && k != "bypass" && k != "heuristic") << k;
  }
  auto cbsh = makeSolver("cbsh");
  EXPECT_EQ(cbsh->name(), "cbsh");
  const ParamList params = cbsh->params();
  auto has = [&](const ParamList& l, const std::string& k, const std::string& v) {
    return std::find(l.begin(), l.end(), std::make_pair(k, v)) != l.end();
  };
  EXPECT_TRUE(has(params, "prioritize_conflicts", "true"));
  EXPECT_TRUE(has(params, "bypass", "true"));
  EXPECT_TRUE(has(params, "heuristic", "wdg"));
  EXPECT_TRUE(has(params, "target_reasoning", "true"));
  EXPECT_TRUE(has(params, "corridor_reasoning", "true"));
  EXPECT_TRUE(has(params, "disjoint_splitting", "true"));
  EXPECT_TRUE(has(params, "rectangle_reasoning", "true"));
  EXPECT_TRUE(has(params, "wdg_nodes", "4"));
  EXPECT_TRUE(has(makeSolver("cbsh", {{"wdg_nodes", "16"}})->params(), "wdg_nodes", "16"));
  // Listed only with wdg, the only heuristic that uses it.
  for (const auto& [k, v] : makeSolver("cbs", {{"heuristic", "dg"}})->params()) {
    EXPECT_NE(k, "wdg_nodes");
  }
  EXPECT_THROW(makeSolver("cbsh", {{"wdg_nodes", "0"}}), InputError);
  EXPECT_THROW(makeSolver("cbsh", {{"wdg_nodes", "-2"}}), InputError);
  EXPECT_FALSE(has(makeSolver("cbsh", {{"target_reasoning", "false"}})->params(),
                   "target_reasoning", "true"));
  const ParamList off = makeSolver("cbsh", {{"bypass", "false"}})->params();
  EXPECT_FALSE(has(off, "bypass", "true"));
  EXPECT_TRUE(has(makeSolver("cbs", {{"heuristic", "cg"}})->params(), "heuristic", "cg"));
  try {
    makeSolver("cbs", {{"heuristic", "wdgx"}});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "parameter 'heuristic': expected none, cg, dg or wdg, got 'wdgx'");
  }
  try {
    makeSolver("cbsh", {{"nope", "1"}});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("solver cbsh: unknown parameter 'nope'", 0), 0u)
        << e.what();
  }
}

TEST(CbsImprovements, MinimumVertexCoverMatchesBruteForce) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 2 + int(rng() % 8);
    std::vector<std::pair<AgentId, AgentId>> edges;
    for (int u = 0; u < n; ++u) {
      for (int v = u + 1; v < n; ++v) {
        if (rng() % 3 == 0) edges.push_back({AgentId(u), AgentId(v)});
      }
    }
    long long best = n;
    for (std::uint32_t mask = 0; mask < (1u << n); ++mask) {
      bool cover = true;
      for (const auto& [u, v] : edges) cover = cover && ((mask >> u & 1) || (mask >> v & 1));
      if (cover) best = std::min<long long>(best, __builtin_popcount(mask));
    }
    EXPECT_EQ(detail::minimumVertexCover(edges), best) << "trial " << trial;
    // A tiny budget still gives a lower bound.
    EXPECT_LE(detail::minimumVertexCover(edges, 3), best);
  }
}

TEST(CbsImprovements, MinimumWeightedVertexCoverMatchesBruteForce) {
  std::mt19937_64 rng(6);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 1 + int(rng() % 7);
    std::vector<std::tuple<AgentId, AgentId, long long>> edges;
    long long top = 0;
    for (int u = 0; u < n; ++u) {
      for (int v = u + 1; v < n; ++v) {
        if (rng() % 2 == 0) continue;
        const long long w = 1 + static_cast<long long>(rng() % 4);
        edges.emplace_back(AgentId(2 * u + 1), AgentId(2 * v + 1), w);  // sparse ids
        top = std::max(top, w);
      }
    }
    // Every assignment of 0..top to each vertex.
    long long best = std::numeric_limits<long long>::max();
    std::vector<long long> x(n, 0);
    for (;;) {
      bool ok = true;
      for (const auto& [u, v, w] : edges) ok = ok && x[u / 2] + x[v / 2] >= w;
      if (ok) best = std::min(best, std::accumulate(x.begin(), x.end(), 0LL));
      int k = 0;
      while (k < n && x[k] == top) x[k++] = 0;
      if (k == n) break;
      ++x[k];
    }
    if (edges.empty()) best = 0;
    EXPECT_EQ(detail::minimumWeightedVertexCover(edges), best) << "trial " << trial;
    // A tiny budget still gives a lower bound, at least the heaviest edge.
    const long long bound = detail::minimumWeightedVertexCover(edges, 2);
    EXPECT_LE(bound, best) << "trial " << trial;
    if (!edges.empty()) {
      EXPECT_GE(bound, top) << "trial " << trial;
    }
  }
}

}  // namespace
}  // namespace mrmp
