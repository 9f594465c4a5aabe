#include "mrmp/experiments/series_schedule.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "mrmp/error.hpp"

namespace mrmp {
namespace {

AgentSchedule untilFailure(int start, int step, int max = 0) {
  AgentSchedule s;
  s.until_failure = true;
  s.start = start;
  s.step = step;
  s.max = max;
  return s;
}

AgentSchedule list(std::vector<int> counts) {
  AgentSchedule s;
  s.until_failure = false;
  s.counts = std::move(counts);
  return s;
}

constexpr int kMany = 1000;

TEST(SeriesSchedule, UntilFirstFailure) {
  const AgentSchedule s = untilFailure(4, 4);
  EXPECT_EQ(runnableCounts(s, {}, {}, kMany), (std::vector<int>{4}));
  EXPECT_EQ(runnableCounts(s, {{4, true}}, {}, kMany), (std::vector<int>{8}));
  EXPECT_EQ(runnableCounts(s, {{4, true}, {8, true}}, {}, kMany), (std::vector<int>{12}));
  // Nothing while a count runs: the next one depends on it.
  EXPECT_TRUE(runnableCounts(s, {{4, true}}, {8}, kMany).empty());
  EXPECT_FALSE(seriesFinished(s, {{4, true}}, {8}, kMany));
  // The first failure ends the series (resuming a series that already failed runs nothing).
  EXPECT_TRUE(runnableCounts(s, {{4, true}, {8, false}}, {}, kMany).empty());
  EXPECT_TRUE(seriesFinished(s, {{4, true}, {8, false}}, {}, kMany));
  EXPECT_TRUE(seriesFinished(s, {{4, false}}, {}, kMany));
}

TEST(SeriesSchedule, UntilFailureBounds) {
  // A max, and the scenario's number of agents, end the series too.
  EXPECT_EQ(runnableCounts(untilFailure(2, 3, 8), {{2, true}, {5, true}}, {}, kMany),
            (std::vector<int>{8}));
  EXPECT_TRUE(seriesFinished(untilFailure(2, 3, 8), {{2, true}, {5, true}, {8, true}}, {}, kMany));
  EXPECT_TRUE(seriesFinished(untilFailure(4, 4), {{4, true}, {8, true}}, {}, 10));
  EXPECT_TRUE(seriesFinished(untilFailure(4, 4), {}, {}, 3));
}

TEST(SeriesSchedule, ExplicitListRunsEveryCount) {
  const AgentSchedule s = list({8, 4, 12});
  EXPECT_EQ(runnableCounts(s, {}, {}, kMany), (std::vector<int>{8, 4, 12}));
  // Failures do not stop a list; running and done counts are not rescheduled.
  EXPECT_EQ(runnableCounts(s, {{4, false}}, {8}, kMany), (std::vector<int>{12}));
  EXPECT_EQ(runnableCounts(s, {}, {}, 10), (std::vector<int>{8, 4}));
  EXPECT_TRUE(seriesFinished(s, {{4, false}, {8, false}, {12, true}}, {}, kMany));
  EXPECT_FALSE(seriesFinished(s, {{4, false}, {8, false}}, {12}, kMany));
}

TEST(SeriesSchedule, CountsBeyondTheScenarioAreReported) {
  // Every count up to the scenario's 10 agents solved: 12 is what the scenario cut off.
  EXPECT_EQ(countsBeyondScenario(untilFailure(4, 4), {{4, true}, {8, true}}, 10),
            (std::vector<int>{12}));
  // A failure, or the sweep's own max, ended the series: not the scenario.
  EXPECT_TRUE(countsBeyondScenario(untilFailure(4, 4), {{4, true}, {8, false}}, 10).empty());
  EXPECT_TRUE(countsBeyondScenario(untilFailure(4, 4, 8), {{4, true}, {8, true}}, 10).empty());
  EXPECT_EQ(countsBeyondScenario(untilFailure(4, 4, 12), {{4, true}, {8, true}}, 10),
            (std::vector<int>{12}));
  // A scenario smaller than the first count.
  EXPECT_EQ(countsBeyondScenario(untilFailure(4, 4), {}, 3), (std::vector<int>{4}));
  EXPECT_EQ(countsBeyondScenario(list({8, 4, 12, 20}), {}, 10), (std::vector<int>{12, 20}));
  EXPECT_TRUE(countsBeyondScenario(list({8, 4}), {}, 10).empty());
}

SweepConfig config(int maps, int scenarios) {
  SweepConfig c;
  for (int m = 0; m < maps; ++m) c.maps.push_back("/data/m" + std::to_string(m) + ".map");
  c.scenario_dir = "/data";
  for (int i = 1; i <= scenarios; ++i) c.scenario_ids.push_back(i);
  c.resolutions = {1, 2, 4};
  c.solvers = {SolverSpec{"cbs", {}, false}, SolverSpec{"cbswp", {}, false}};
  c.seeds = {1, 2};
  return c;
}

TEST(SeriesSchedule, PlanIsSortedAndComplete) {
  const std::vector<Series> series = planSeries(config(3, 4));
  ASSERT_EQ(series.size(), 3u * 3u * 4u * 2u * 2u);
  EXPECT_EQ(series.front().map_name, "m0");
  EXPECT_EQ(series.front().scenario_file, "/data/m0-random-1.scen");
  EXPECT_EQ(series.front().params_text, "ll_max_expansions=0;hl_conflict_ties=true;ll_cat=true");
  std::set<std::string> keys;
  for (const Series& s : series) keys.insert(s.key());
  EXPECT_EQ(keys.size(), series.size());
  // Same config, same order.
  const std::vector<Series> again = planSeries(config(3, 4));
  for (std::size_t i = 0; i < series.size(); ++i) EXPECT_EQ(series[i].key(), again[i].key());
}

TEST(SeriesSchedule, ShardsPartitionTheSeries) {
  const std::vector<Series> all = planSeries(config(3, 5));
  for (const int n : {1, 2, 3, 7, 200}) {
    std::multiset<std::string> seen;
    std::size_t smallest = all.size();
    std::size_t largest = 0;
    for (int i = 1; i <= n; ++i) {
      const std::vector<Series> part = shardSeries(all, Shard{i, n});
      smallest = std::min(smallest, part.size());
      largest = std::max(largest, part.size());
      for (const Series& s : part) seen.insert(s.key());
    }
    EXPECT_EQ(seen.size(), all.size()) << n << " shards";
    for (const Series& s : all) EXPECT_EQ(seen.count(s.key()), 1u) << s.key();
    EXPECT_LE(largest - smallest, 1u) << n << " shards";
  }
}

TEST(SeriesSchedule, ParsesShards) {
  EXPECT_EQ(parseShard("3/8").index, 3);
  EXPECT_EQ(parseShard("3/8").count, 8);
  for (const char* bad : {"0/4", "5/4", "1", "a/b", "1/0", "2/3x", "/3"}) {
    EXPECT_THROW(parseShard(bad), InputError) << bad;
  }
}

}  // namespace
}  // namespace mrmp
