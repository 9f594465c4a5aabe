// Google Benchmark micro-benchmarks of the hot pieces: roadmap building, the low-level search,
// conflict detection. Maps are generated, so the benchmarks run anywhere.

#include <benchmark/benchmark.h>

#include "envs/grid_problem.hpp"
#include "envs/map_generator.hpp"
#include "solvers/solver_registry.hpp"
#include "solvers/space_time_astar.hpp"

namespace {

mrmp::GridMap randomMap(int size, double pct) {
  mrmp::MapGenParams p;
  p.kind = mrmp::MapKind::Random;
  p.width = p.height = size;
  p.obstacles_pct = pct;
  p.seed = 1;
  return mrmp::generateMap(p);
}

void BM_HybridGridRoadmap(benchmark::State& state) {
  const mrmp::GridMap map = randomMap(256, 20);
  mrmp::HybridGridParams params;
  params.resolution = int(state.range(0));
  std::size_t vertices = 0;
  for (auto _ : state) {
    const auto g = mrmp::buildHybridGridRoadmap(map, params);
    vertices = g.roadmap->numVertices();
    benchmark::DoNotOptimize(vertices);
  }
  state.counters["vertices"] = double(vertices);
}
BENCHMARK(BM_HybridGridRoadmap)->Arg(1)->Arg(2)->Arg(4)->Unit(benchmark::kMillisecond);

void BM_SpaceTimeAStar(benchmark::State& state) {
  const mrmp::GridMap map = randomMap(64, 20);
  mrmp::GridSettings settings;
  settings.resolution = int(state.range(0));
  auto setting = std::make_shared<const mrmp::GridSetting>(map, settings);
  const auto scen = mrmp::generateScenario(map, "m.map", 32, 1);
  const mrmp::GridProblem p = mrmp::makeGridProblem(setting, scen, 32);
  std::vector<mrmp::DistanceTable> h;
  for (const auto& a : p.instance.agents) h.emplace_back(*a.roadmap, a.goal);
  mrmp::SpaceTimeAStar astar;
  mrmp::ConstraintTable table;
  const mrmp::Termination term;
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& a = p.instance.agents[i % 32];
    table.reset(a.goal);
    table.forbidVertex(a.goal, 20);  // one constraint at the goal: a wait or detour
    benchmark::DoNotOptimize(astar.search(*a.roadmap, a.start, h[i % 32], table, term));
    ++i;
  }
}
BENCHMARK(BM_SpaceTimeAStar)->Arg(1)->Arg(4)->Unit(benchmark::kMicrosecond);

void BM_FirstConflict(benchmark::State& state) {
  const mrmp::GridMap map = randomMap(32, 10);
  mrmp::GridSettings settings;
  settings.resolution = int(state.range(0));
  auto setting = std::make_shared<const mrmp::GridSetting>(map, settings);
  const int n = int(state.range(1));
  const auto scen = mrmp::generateScenario(map, "m.map", n, 2);
  const mrmp::GridProblem p = mrmp::makeGridProblem(setting, scen, n);
  mrmp::Solution independent;
  mrmp::SpaceTimeAStar astar;
  mrmp::ConstraintTable table;
  for (const auto& a : p.instance.agents) {
    table.reset(a.goal);
    independent.push_back(
        astar.search(*a.roadmap, a.start, mrmp::DistanceTable(*a.roadmap, a.goal), table, {}).path);
  }
  for (auto _ : state) benchmark::DoNotOptimize(p.conflicts->firstConflict(independent));
}
BENCHMARK(BM_FirstConflict)
    ->Args({1, 32})
    ->Args({4, 32})
    ->Args({4, 64})
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
