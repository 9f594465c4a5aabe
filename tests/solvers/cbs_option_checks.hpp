#pragma once
// Checks shared by the tests of CBS's improvement options: a boolean option's parsing and
// recording, and random grid instances on which option variants must keep vanilla CBS's cost.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "grid_instances.hpp"
#include "mrmp/solvers/solver_registry.hpp"
#include "solve_check.hpp"

namespace mrmp::testing {

/// Boolean CBS option `key`: absent from vanilla CBS's parameters, recorded as "true" when set,
/// in cbsh's parameters exactly when `in_cbsh` (and gone when cbsh sets it false), and a bad
/// value or a solver without it is an InputError.
inline void expectBooleanCbsOption(const std::string& key, bool in_cbsh) {
  auto has = [](const ParamList& l, const std::string& k) {
    return std::any_of(l.begin(), l.end(), [&](const auto& kv) { return kv.first == k; });
  };
  EXPECT_FALSE(has(makeSolver("cbs")->params(), key));
  EXPECT_EQ(has(makeSolver("cbsh")->params(), key), in_cbsh);
  EXPECT_FALSE(has(makeSolver("cbsh", {{key, "false"}})->params(), key));
  const ParamList on = makeSolver("cbs", {{key, "true"}})->params();
  EXPECT_NE(std::find(on.begin(), on.end(), std::make_pair(key, std::string("true"))), on.end());
  EXPECT_THROW(makeSolver("cbs", {{key, "maybe"}}), InputError);
  EXPECT_THROW(makeSolver("cbs", {{key, "2"}}), InputError);
  EXPECT_THROW(makeSolver("cbswp", {{key, "true"}}), InputError);
  EXPECT_THROW(makeSolver("pbs", {{key, "true"}}), InputError);
}

/// A solver and its parameters.
struct SolverVariant {
  std::string solver;
  ParamList params;
};

/// "solver key=value ...", for traces.
inline std::string describe(const SolverVariant& v) {
  std::string s = v.solver;
  for (const auto& [k, val] : v.params) s += " " + k + "=" + val;
  return s;
}

/// The random map and agents of one trial (resolution: for the hybrid grid problems of
/// compareWithVanillaOnRandomGrids).
struct RandomGrid {
  int width, height, obstacles, agents, resolution = 1;
};

/// For `trials` random instances: grid(trial) gives the map size, the number of obstacles and
/// of agents (obstacle and start/goal cells drawn from `seed`), make(map, cells, trial) the
/// problem (an InputError skips the trial). Every variant solves what vanilla CBS (with
/// `vanilla` parameters, 2 s) solves, within 20 s, validly and at its cost. Returns the number of
/// instances compared.
template <class Grid, class Make>
int compareWithVanilla(std::uint64_t seed, int trials, Grid grid, Make make,
                       const std::vector<SolverVariant>& variants,
                       const ParamList& vanilla_params) {
  std::mt19937_64 rng(seed);
  int compared = 0;
  for (int trial = 0; trial < trials; ++trial) {
    const RandomGrid g = grid(trial);
    GridMap map(g.width, g.height);
    for (int k = 0; k < g.obstacles; ++k) {
      map.setBlocked(int(rng() % g.width), int(rng() % g.height));
    }
    const auto cells = randomStartsAndGoals(map, g.agents, rng);
    if (!cells) continue;
    Problem p;
    try {
      p = make(map, *cells, trial);
    } catch (const InputError&) {
      continue;  // an unreachable goal or a start off the roadmap: not a test instance
    }
    SCOPED_TRACE("trial " + std::to_string(trial));
    const SolveResult vanilla = solveWith("cbs", p, 2, vanilla_params);
    if (!vanilla.solved()) continue;  // unsolvable, or too hard for a unit test
    for (const SolverVariant& v : variants) {
      SCOPED_TRACE(describe(v));
      const SolveResult res = solveWith(v.solver, p, 20, v.params);
      EXPECT_TRUE(res.solved()) << toString(res.status);
      if (!res.solved()) continue;
      expectValid(p, res);
      EXPECT_EQ(sumOfCosts(res.solution), sumOfCosts(vanilla.solution));
    }
    ++compared;
  }
  return compared;
}

/// compareWithVanilla on hybrid grid problems at grid(trial).resolution, against vanilla CBS
/// with SIPP.
template <class Grid>
int compareWithVanillaOnRandomGrids(std::uint64_t seed, int trials, Grid grid,
                                    const std::vector<SolverVariant>& variants) {
  return compareWithVanilla(seed, trials, grid,
                            [&](const GridMap& map, const std::vector<Cells>& cells, int trial) {
                              return gridProblem(map, grid(trial).resolution, cells);
                            },
                            variants, {{"low_level", "sipp"}});
}

}  // namespace mrmp::testing
