// Solvers respect a Termination that has already fired before their first search: on a large
// roadmap they build no distance table (each would be a breadth-first search over every vertex)
// and run no low-level search, and return timeout or interrupted.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "mrmp/envs/problem.hpp"
#include "mrmp/error.hpp"
#include "mrmp/solvers/distance_table.hpp"
#include "mrmp/solvers/solver_registry.hpp"

namespace mrmp {
namespace {

// An open 64 x 64 map at r = 8: 505 x 505 = 255025 vertices; ten agents across it.
Problem largeProblem() {
  GridSettings settings;
  settings.resolution = 8;
  auto setting = buildGridSetting(GridMap(64, 64), settings);
  Scenario scen;
  scen.file = "large.scen";
  for (int i = 0; i < 10; ++i) {
    ScenarioEntry e;
    e.map_width = 64;
    e.map_height = 64;
    e.start_x = 3 * i;
    e.start_y = 0;
    e.goal_x = 63 - 3 * i;
    e.goal_y = 63;
    e.line = i + 2;
    scen.entries.push_back(e);
  }
  return buildGridProblem(setting, scen, 10);
}

void expectStoppedBeforeAnySearch(const Problem& p, const Termination& term, SolveStatus expected) {
  for (const auto& name : solverNames()) {
    SCOPED_TRACE(name);
    DistanceCache cache;
    auto solver = makeSolver(name, {});
    const SolveResult r = solver->solve(SolveInput{p.instance, *p.conflicts, term, &cache});
    EXPECT_EQ(r.status, expected) << toString(r.status);
    EXPECT_EQ(cache.size(), 0u);  // not one distance table built
    EXPECT_EQ(r.stats.ll_searches, 0u);
    EXPECT_EQ(r.stats.ll_expanded, 0u);
  }
}

TEST(SolverTermination, PassedDeadlineIsATimeoutWithoutDistanceTables) {
  const Problem p = largeProblem();
  ASSERT_GT(p.setting->grid->roadmap->numVertices(), 250000u);
  Termination term;
  term.setTimeLimit(1e-6);
  std::this_thread::sleep_for(std::chrono::milliseconds(2));
  expectStoppedBeforeAnySearch(p, term, SolveStatus::Timeout);
}

TEST(SolverTermination, SetStopFlagIsInterruptedWithoutDistanceTables) {
  const Problem p = largeProblem();
  std::atomic<bool> stop{true};
  Termination term;
  term.setStopFlag(&stop);
  expectStoppedBeforeAnySearch(p, term, SolveStatus::Interrupted);
}

TEST(SolverTermination, CachedTablesAreUsedButNoSearchStarts) {
  // Tables already in the cache (as a sweep precomputes them) are taken; the first missing one
  // stops the session.
  const Problem p = largeProblem();
  DistanceCache cache;
  for (AgentId a = 0; a < 3; ++a) {
    cache.get(*p.instance.agents[a].roadmap, p.instance.agents[a].goal);
  }
  std::atomic<bool> stop{true};
  Termination term;
  term.setStopFlag(&stop);
  auto solver = makeSolver("cbs", {});
  const SolveResult r = solver->solve(SolveInput{p.instance, *p.conflicts, term, &cache});
  EXPECT_EQ(r.status, SolveStatus::Interrupted);
  EXPECT_EQ(cache.size(), 3u);
  EXPECT_EQ(r.stats.ll_searches, 0u);
}

TEST(DistanceTableTermination, StopsWithInterruptedAndIsNotCached) {
  const Problem p = largeProblem();
  const Roadmap& roadmap = *p.setting->grid->roadmap;
  const VertexId goal = p.instance.agents[0].goal;
  std::atomic<bool> stop{true};
  Termination term;
  term.setStopFlag(&stop);
  try {
    DistanceTable table(roadmap, goal, &term);
    FAIL() << "a stopped table was built";
  } catch (const Interrupted& e) {
    EXPECT_EQ(e.reason(), StopReason::Interrupted);
    EXPECT_EQ(e.step(), "distance table");
  }
  DistanceCache cache;
  EXPECT_THROW(cache.get(roadmap, goal, &term), Interrupted);
  EXPECT_EQ(cache.size(), 0u);

  // Not stopped: the same distances as without a termination.
  stop = false;
  const DistanceTable with(roadmap, goal, &term), without(roadmap, goal);
  for (VertexId v = 0; v < roadmap.numVertices(); ++v) ASSERT_EQ(with[v], without[v]) << v;
}

// A CPU-time deadline counts the computation of the thread that set it, not sleep, and any
// thread sees it.
TEST(CpuDeadline, SleepDoesNotCountAndBusyWorkDoes) {
  Termination term;
  term.setCpuTimeLimit(0.05);
  EXPECT_TRUE(term.cpuDeadline());
  std::this_thread::sleep_for(std::chrono::milliseconds(150));
  EXPECT_EQ(term.check(), StopReason::None);
  StopReason seen_elsewhere = StopReason::Deadline;
  std::thread([&] { seen_elsewhere = term.check(); }).join();
  EXPECT_EQ(seen_elsewhere, StopReason::None);
  // Spin until the deadline fires (bounded in wall time, so a broken clock fails, not hangs).
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  volatile std::uint64_t work = 0;
  while (term.check() == StopReason::None && std::chrono::steady_clock::now() < give_up) {
    for (int i = 0; i < 10000; ++i) work = work + 1;
  }
  EXPECT_EQ(term.check(), StopReason::Deadline);
  std::thread([&] { seen_elsewhere = term.check(); }).join();
  EXPECT_EQ(seen_elsewhere, StopReason::Deadline);
  // A wall-clock limit replaces it, and back.
  term.setTimeLimit(60);
  EXPECT_FALSE(term.cpuDeadline());
  EXPECT_EQ(term.check(), StopReason::None);
  term.setCpuTimeLimit(0);
  EXPECT_EQ(term.check(), StopReason::None);
}

}  // namespace
}  // namespace mrmp
