// Google Benchmark micro-benchmarks of the hot pieces: roadmap building, the low-level search,
// conflict detection, the low level's view of the other agents. Maps are generated, so the
// benchmarks run anywhere.

#include <benchmark/benchmark.h>

#include <filesystem>

#include "mrmp/envs/map_generator.hpp"
#include "mrmp/envs/problem.hpp"
#include "mrmp/envs/problem_file.hpp"
#include "mrmp/envs/roadmap_conflict_checker.hpp"
#include "mrmp/roadmaps/prm_roadmap.hpp"
#include "mrmp/solvers/sipp.hpp"
#include "mrmp/solvers/solver_registry.hpp"
#include "mrmp/solvers/space_time_astar.hpp"
#include "mrmp/solvers/team_view.hpp"

namespace {

mrmp::GridMap randomMap(int size, double pct) {
  mrmp::MapGenParams p;
  p.kind = mrmp::MapKind::Random;
  p.width = p.height = size;
  p.obstacles_pct = pct;
  p.seed = 1;
  return mrmp::generateMap(p);
}

// The low-level benchmarks' queries: the first `agents` agents of a scenario generated with
// `seed` on `map` at resolution r, and each agent's distances to its goal.
struct LowLevelQueries {
  mrmp::Problem problem;
  std::vector<mrmp::DistanceTable> h;
};
LowLevelQueries lowLevelQueries(const mrmp::GridMap& map, int r, int agents, std::uint64_t seed) {
  mrmp::GridSettings settings;
  settings.resolution = r;
  auto setting = mrmp::buildGridSetting(map, settings);
  const auto scen = mrmp::generateScenario(map, "m.map", agents, seed);
  LowLevelQueries q{mrmp::buildGridProblem(setting, scen, agents), {}};
  for (const auto& a : q.problem.instance.agents) q.h.emplace_back(*a.roadmap, a.goal);
  return q;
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
  const LowLevelQueries q = lowLevelQueries(randomMap(64, 20), int(state.range(0)), 32, 1);
  const mrmp::Problem& p = q.problem;
  const std::vector<mrmp::DistanceTable>& h = q.h;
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

// A waiting-heavy query, space-time A* (range(0) = 0) against SIPP (1) at resolution range(1):
// each agent's goal is occupied until 40 timesteps after the agent could first be there (another
// agent leaving late), so every state that can still make it in time ties on f; with range(2),
// ties go to fewer conflicts with the other agents' unconstrained paths (an avoidance table).
void BM_LowLevelWaiting(benchmark::State& state) {
  const LowLevelQueries q = lowLevelQueries(randomMap(64, 20), int(state.range(1)), 16, 3);
  const mrmp::Problem& p = q.problem;
  const std::vector<mrmp::DistanceTable>& h = q.h;
  mrmp::LowLevelParams params;
  params.kind = state.range(0) ? mrmp::LowLevelKind::Sipp : mrmp::LowLevelKind::AStar;
  mrmp::SpaceTimeAStar astar(params);
  mrmp::Sipp sipp(params);
  mrmp::ConstraintTable table;
  const mrmp::Termination term;
  std::vector<mrmp::ConflictAvoidanceTable> cats(16);
  if (state.range(2)) {
    std::vector<mrmp::Path> paths;
    for (std::size_t a = 0; a < 16; ++a) {
      table.reset(p.instance.agents[a].goal);
      paths.push_back(
          astar.search(*p.instance.agents[a].roadmap, p.instance.agents[a].start, h[a], table, term)
              .path);
    }
    for (std::size_t a = 0; a < 16; ++a) {
      std::vector<mrmp::Reservation> res;
      for (std::size_t b = 0; b < 16; ++b) {
        if (b == a) continue;
        for (const mrmp::PathStep& s : paths[b]) {
          res.push_back({mrmp::Reservation::Kind::Vertex, false, s.vertex, s.time});
        }
      }
      cats[a].add(res);
    }
  }
  std::uint64_t expanded = 0, searches = 0;
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t a = i++ % 16;
    const auto& agent = p.instance.agents[a];
    table.reset(agent.goal);
    const mrmp::Timestep busy = h[a][agent.start] + 40;
    for (mrmp::Timestep t = 0; t < busy; ++t) table.forbidVertex(agent.goal, t);
    const mrmp::ConflictAvoidanceTable* cat = state.range(2) ? &cats[a] : nullptr;
    const mrmp::LowLevelResult r =
        params.kind == mrmp::LowLevelKind::Sipp
            ? sipp.search(*agent.roadmap, agent.start, h[a], table, term, cat)
            : astar.search(*agent.roadmap, agent.start, h[a], table, term, cat);
    expanded += r.expanded;
    ++searches;
    benchmark::DoNotOptimize(r);
  }
  state.counters["expanded"] = double(expanded) / double(std::max<std::uint64_t>(searches, 1));
}
// Whole solves of PBS (range(0) = 0) and PP (1) with space-time A* (range(1) = 0) or SIPP (1)
// at resolution range(2), on a random 32 x 32 map with 10 % obstacles: what decides the default
// low level of the priority solvers.
void BM_PrioritySolverLowLevel(benchmark::State& state) {
  const mrmp::GridMap map = randomMap(32, 10);
  mrmp::GridSettings settings;
  settings.resolution = int(state.range(2));
  auto setting = mrmp::buildGridSetting(map, settings);
  const int n = settings.resolution == 1 ? 32 : settings.resolution == 2 ? 20 : 12;
  std::vector<mrmp::Problem> problems;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const auto scen = mrmp::generateScenario(map, "m.map", n, seed);
    problems.push_back(mrmp::buildGridProblem(setting, scen, n));
  }
  auto solver = mrmp::makeSolver(state.range(0) ? "pp" : "pbs",
                                 {{"low_level", state.range(1) ? "sipp" : "astar"}});
  double expanded = 0, solved = 0, runs = 0;
  std::size_t i = 0;
  for (auto _ : state) {
    const mrmp::Problem& p = problems[i++ % problems.size()];
    const mrmp::Termination term = mrmp::Termination::after(30);
    const mrmp::SolveResult r = solver->solve({p.instance, *p.conflicts, term, nullptr});
    expanded += double(r.stats.ll_expanded);
    solved += r.solved() ? 1 : 0;
    ++runs;
  }
  state.counters["ll_expanded"] = expanded / std::max(runs, 1.0);
  state.counters["solved"] = solved / std::max(runs, 1.0);
}
BENCHMARK(BM_PrioritySolverLowLevel)
    ->ArgNames({"pp", "sipp", "r"})
    ->ArgsProduct({{0, 1}, {0, 1}, {1, 2, 4}})
    ->Unit(benchmark::kMillisecond);

BENCHMARK(BM_LowLevelWaiting)
    ->ArgNames({"sipp", "r", "cat"})
    ->ArgsProduct({{0, 1}, {1, 4}, {0, 1}})
    ->Unit(benchmark::kMicrosecond);

// A query that must exhaust plateaus of equal f, space-time A* (range(0) = 0) against SIPP (1)
// at resolution range(1): another agent passes through the goal 30 timesteps after the agent
// could first be there, occupying the goal at that time and every neighbour of the goal one
// timestep before and after; so the first two values of f that the goal's free time allows
// have no path, and every state that could still make them is expanded first (the shape of a
// CBS node's search after a conflict at the goal, or of CBSw/P's under a reserved path).
void BM_LowLevelGoalPassedLate(benchmark::State& state) {
  const LowLevelQueries q = lowLevelQueries(randomMap(32, 10), int(state.range(1)), 16, 5);
  const mrmp::Problem& p = q.problem;
  const std::vector<mrmp::DistanceTable>& h = q.h;
  mrmp::LowLevelParams params;
  params.kind = state.range(0) ? mrmp::LowLevelKind::Sipp : mrmp::LowLevelKind::AStar;
  mrmp::SpaceTimeAStar astar(params);
  mrmp::Sipp sipp(params);
  std::vector<mrmp::ConstraintTable> tables;
  for (const auto& agent : p.instance.agents) {
    mrmp::ConstraintTable& table = tables.emplace_back(agent.goal);
    const mrmp::Roadmap& r = *agent.roadmap;
    const mrmp::Timestep pass = h[tables.size() - 1][agent.start] + 30;
    table.forbidVertex(agent.goal, pass);
    for (mrmp::EdgeId e = r.edgesBegin(agent.goal); e < r.edgesEnd(agent.goal); ++e) {
      for (mrmp::Timestep t = pass - 1; t <= pass + 1; ++t) table.forbidVertex(r.target(e), t);
    }
  }
  const mrmp::Termination term;
  std::uint64_t expanded = 0, searches = 0;
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t a = i++ % 16;
    const auto& agent = p.instance.agents[a];
    const mrmp::LowLevelResult r =
        params.kind == mrmp::LowLevelKind::Sipp
            ? sipp.search(*agent.roadmap, agent.start, h[a], tables[a], term)
            : astar.search(*agent.roadmap, agent.start, h[a], tables[a], term);
    expanded += r.expanded;
    ++searches;
    benchmark::DoNotOptimize(r);
  }
  state.counters["expanded"] = double(expanded) / double(std::max<std::uint64_t>(searches, 1));
}
BENCHMARK(BM_LowLevelGoalPassedLate)
    ->ArgNames({"sipp", "r"})
    ->ArgsProduct({{0, 1}, {1, 4}})
    ->Unit(benchmark::kMicrosecond);

void BM_FirstConflict(benchmark::State& state) {
  const mrmp::GridMap map = randomMap(32, 10);
  mrmp::GridSettings settings;
  settings.resolution = int(state.range(0));
  auto setting = mrmp::buildGridSetting(map, settings);
  const int n = int(state.range(1));
  const auto scen = mrmp::generateScenario(map, "m.map", n, 2);
  const mrmp::Problem p = mrmp::buildGridProblem(setting, scen, n);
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

// Independent shortest paths of a generated team, and a second path per agent (with a wait).
struct Team {
  mrmp::Problem problem;
  mrmp::Solution paths, alternatives;
};

Team makeTeam(int resolution, int n) {
  const mrmp::GridMap map = randomMap(32, 10);
  mrmp::GridSettings settings;
  settings.resolution = resolution;
  auto setting = mrmp::buildGridSetting(map, settings);
  Team team{mrmp::buildGridProblem(setting, mrmp::generateScenario(map, "m.map", n, 3), n), {}, {}};
  mrmp::SpaceTimeAStar astar;
  mrmp::ConstraintTable table;
  for (const auto& a : team.problem.instance.agents) {
    const mrmp::DistanceTable h(*a.roadmap, a.goal);
    table.reset(a.goal);
    team.paths.push_back(astar.search(*a.roadmap, a.start, h, table, {}).path);
    table.forbidVertex(team.paths.back()[1].vertex, 1);
    team.alternatives.push_back(astar.search(*a.roadmap, a.start, h, table, {}).path);
  }
  return team;
}

// What the low level needs before each replan of agent a: the avoidance table of the others.
// Incremental: the team view replaces the path of the agent that changed.
void BM_AvoidanceIncremental(benchmark::State& state) {
  const int n = int(state.range(1));
  const Team team = makeTeam(int(state.range(0)), n);
  mrmp::TeamView view(*team.problem.conflicts, team.problem.instance, true);
  for (int a = 0; a < n; ++a) view.set(mrmp::AgentId(a), std::uint32_t(a), team.paths[a]);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto a = mrmp::AgentId(i % n);
    const bool alt = (i / n) % 2 == 0;
    view.set(a, std::uint32_t(alt ? n + a : a), alt ? team.alternatives[a] : team.paths[a]);
    benchmark::DoNotOptimize(view.avoidance(a)->atVertex(team.paths[a].back().vertex, 1));
    ++i;
  }
}
BENCHMARK(BM_AvoidanceIncremental)->Args({1, 32})->Args({4, 32})->Unit(benchmark::kMicrosecond);

// From scratch: every other agent's reservations recomputed into a fresh table.
void BM_AvoidanceRebuild(benchmark::State& state) {
  const int n = int(state.range(1));
  const Team team = makeTeam(int(state.range(0)), n);
  const mrmp::Instance& inst = team.problem.instance;
  mrmp::ConflictAvoidanceTable cat;
  std::vector<mrmp::Reservation> r;
  std::size_t i = 0;
  for (auto _ : state) {
    const auto a = mrmp::AgentId(i % n);
    cat.clear();
    for (mrmp::AgentId b = 0; b < mrmp::AgentId(n); ++b) {
      if (b == a) continue;
      r.clear();
      mrmp::reservationsFor(*team.problem.conflicts, a, b, inst.roadmap(b), team.paths[b], r);
      cat.add(r);
    }
    benchmark::DoNotOptimize(cat.atVertex(team.paths[a].back().vertex, 1));
    ++i;
  }
}
BENCHMARK(BM_AvoidanceRebuild)->Args({1, 32})->Args({4, 32})->Unit(benchmark::kMicrosecond);

// A PRM in a free 100 x 100 square (R2, k = 10): sampling and the nearest-neighbour queries,
// with a motion check that accepts everything. Argument: vertices.
void BM_PrmBuild(benchmark::State& state) {
  mrmp::PrmParams params;
  params.vertices = std::size_t(state.range(0));
  params.k = 10;
  params.seed = 1;
  const mrmp::StateValidity free_state = [](const double*) { return true; };
  const mrmp::MotionValidity free_motion = [](const double*, const double*) { return true; };
  std::size_t edges = 0;
  for (auto _ : state) {
    const mrmp::Roadmap r = mrmp::buildPrmRoadmap(mrmp::ConfigSpace::R2, {0, 100, 0, 100},
                                                  free_state, free_motion, params, {});
    edges = r.numEdges();
  }
  state.counters["edges"] = double(edges);
}
BENCHMARK(BM_PrmBuild)->Arg(2000)->Arg(20000)->Unit(benchmark::kMillisecond);

// The swept conflict tables of examples/problems/warehouse.yaml (three robot types on SE(2) PRMs,
// one of them a mesh): the slow part of setting up robot problems. Argument: threads.
void BM_SweptConflictTable(benchmark::State& state) {
  static const mrmp::Problem problem = [] {
    const auto file = std::filesystem::path(__FILE__).parent_path().parent_path() / "examples" /
                      "problems" / "warehouse.yaml";
    mrmp::ProblemSpec spec = mrmp::parseProblemFile(file.string());
    spec.edge_check = mrmp::EdgeCheck::Midpoint;  // the roadmaps only: the tables are measured
    return mrmp::buildProblem(spec);
  }();
  mrmp::RoadmapConflictOptions options;
  options.threads = unsigned(state.range(0));
  std::size_t entries = 0;
  for (auto _ : state) {
    const mrmp::RoadmapConflictChecker checker(problem.instance, problem.bodies,
                                               mrmp::EdgeCheck::Swept, nullptr, {}, options);
    entries = checker.tableEntries();
  }
  state.counters["entries"] = double(entries);
}
BENCHMARK(BM_SweptConflictTable)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime()
    ->MeasureProcessCPUTime();  // CPU of all threads, not of the main thread only

}  // namespace

BENCHMARK_MAIN();
