// The sweep runner end to end through the built CLI: resuming after SIGKILL and SIGINT, shards
// merged into one run, out-of-memory children; and the child-process outcomes.

#include "mrmp/experiments/sweep_runner.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <map>
#include <memory>
#include <string>
#include <thread>

#include "experiment_fixture.hpp"
#include "mrmp/experiments/csv_table.hpp"
#include "mrmp/experiments/instance_runner.hpp"
#include "mrmp/experiments/result_row.hpp"

namespace mrmp {
namespace {

using testing::ScratchDir;

/// Instance key -> "status cost" of a results file, checking it has no duplicate or partial row.
std::map<std::string, std::string> outcomes(const std::string& path) {
  const std::string text = testing::slurp(path);
  EXPECT_FALSE(text.empty()) << path;
  if (!text.empty()) {
    EXPECT_EQ(text.back(), '\n') << path;
  }
  const CsvTable t = readCsv(path);
  EXPECT_EQ(t.header, resultColumns());
  std::map<std::string, std::string> out;
  for (const auto& fields : t.rows) {
    const ResultRow r = rowFromFields(fields);
    const std::string key = rowSeriesKey(r) + "|" + std::to_string(r.agents);
    EXPECT_TRUE(out.emplace(key, r.status + " " + fields[6]).second) << "duplicate " << key;
    if (r.solved()) {
      EXPECT_EQ(r.valid, std::optional<bool>(true)) << key;
    }
  }
  return out;
}

class SweepRunnerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::make_unique<ScratchDir>("sweep");
    MapGenParams p;
    p.width = 10;
    p.height = 10;
    testing::writeMap(dir_->path(), "empty-10-10", p, 3, 8);
    p.kind = MapKind::Random;
    p.obstacles_pct = 10;
    const GridMap random = testing::writeMap(dir_->path(), "random-10-10-10", p, 3, 8);
    // Scenario 2 of the random map gets a blocked goal at its 6th agent: its series fail with an
    // `error` row at 6 agents, deterministically.
    const std::string scen = *dir_ / "random-10-10-10-random-2.scen";
    Scenario s = loadMovingAiScenario(scen);
    for (int y = 0; y < random.height(); ++y) {
      for (int x = 0; x < random.width(); ++x) {
        if (random.blocked(x, y)) {
          s.entries[5].goal_x = x;
          s.entries[5].goal_y = y;
        }
      }
    }
    saveMovingAiScenario(s, scen);
    testing::spit(*dir_ / "sweep.yaml",
                  "maps: [.]\nscenarios: {dir: ., ids: [1, 2, 3]}\nresolutions: [1, 2]\n"
                  "solvers: [cbs, cbswp]\nagents: {start: 2, step: 2}\ntime_limit: 30\n");
    ASSERT_EQ(testing::runCli(
                  {"experiment", *dir_ / "sweep.yaml", "--out", *dir_ / "whole", "--jobs", "2"},
                  *dir_ / "whole.log"),
              0)
        << testing::slurp(*dir_ / "whole.log");
    whole_ = outcomes(*dir_ / "whole/results.csv");
  }
  static void TearDownTestSuite() { dir_.reset(); }

  /// Starts the sweep into `out`, stops it with `signal` once it wrote `rows` rows, then reruns
  /// it to the end; returns the rows written before the stop.
  static int interruptAndResume(const std::string& out, int signal, int rows) {
    const std::string results = *dir_ / (out + "/results.csv");
    const pid_t pid =
        testing::startCli({"experiment", *dir_ / "sweep.yaml", "--out", *dir_ / out, "--jobs", "2"},
                          *dir_ / (out + ".log"));
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (testing::countLines(results) < rows + 1 && std::chrono::steady_clock::now() < give_up) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    ::kill(pid, signal);
    const int code = testing::waitCli(pid);
    if (signal == SIGINT) {
      EXPECT_EQ(code, 1) << testing::slurp(*dir_ / (out + ".log"));
      EXPECT_NE(testing::slurp(*dir_ / (out + ".log")).find("interrupted"), std::string::npos);
    } else {
      EXPECT_EQ(code, -SIGKILL);
    }
    const int written = testing::countLines(results) - 1;
    EXPECT_EQ(testing::runCli({"experiment", *dir_ / "sweep.yaml", "--out", *dir_ / out},
                              *dir_ / (out + ".rerun.log")),
              0)
        << testing::slurp(*dir_ / (out + ".rerun.log"));
    return written;
  }

  static std::unique_ptr<ScratchDir> dir_;
  static std::map<std::string, std::string> whole_;
};

std::unique_ptr<ScratchDir> SweepRunnerTest::dir_;
std::map<std::string, std::string> SweepRunnerTest::whole_;

TEST_F(SweepRunnerTest, UninterruptedRunFollowsTheProtocol) {
  // 24 series; every series starts at 2 agents; the broken scenario stops at 6 with an error.
  EXPECT_GT(whole_.size(), 24u);
  int errors = 0;
  for (const auto& [key, outcome] : whole_) {
    if (outcome.rfind("error", 0) == 0) {
      ++errors;
      EXPECT_NE(key.find("random-10-10-10|"), std::string::npos) << key;
      EXPECT_EQ(key.substr(key.size() - 2), "|6") << key;
    }
  }
  EXPECT_EQ(errors, 4);  // 2 resolutions x 2 solvers
  const std::string log = testing::slurp(*dir_ / "whole.log");
  EXPECT_NE(log.find("note: random-10-10-10 r=1 scenario 2 cbs"), std::string::npos) << log;
  // maps.csv lists the maps for the report's vertex counts.
  EXPECT_EQ(readCsv(*dir_ / "whole/maps.csv").rows.size(), 2u);
  // Rerunning a finished sweep runs nothing.
  ASSERT_EQ(testing::runCli({"experiment", *dir_ / "sweep.yaml", "--out", *dir_ / "whole"},
                            *dir_ / "again.log"),
            0);
  EXPECT_NE(testing::slurp(*dir_ / "again.log").find(" 0 instances run"), std::string::npos)
      << testing::slurp(*dir_ / "again.log");
  EXPECT_EQ(outcomes(*dir_ / "whole/results.csv"), whole_);
}

TEST_F(SweepRunnerTest, SeriesStoppedByTheScenarioSizeAreNoted) {
  // The scenarios have 8 agents: a series that solved 2, 4, 6 and 8 would go on to 10.
  const std::string log = testing::slurp(*dir_ / "whole.log");
  EXPECT_NE(log.find("note: empty-10-10 r=1 scenario 1 cbs (ll_max_expansions=0;"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("): not run with 10 agents: " + (*dir_ / "empty-10-10-random-1.scen") +
                     " has only 8\n"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find(" series stopped early: their scenario has fewer agents"), std::string::npos)
      << log;
}

TEST(SweepRunner, ListedCountsAboveTheScenarioAreNotedAndCounted) {
  const ScratchDir dir("beyond");
  MapGenParams p;
  p.width = 6;
  p.height = 6;
  testing::writeMap(dir.path(), "empty-6-6", p, 1, 3);
  testing::spit(dir / "beyond.yaml",
                "maps: [.]\nscenarios: {dir: ., ids: [1]}\nresolutions: [1]\n"
                "solvers: [cbs]\nagents: [2, 5, 9]\ntime_limit: 10\n");
  const SweepConfig config = loadSweepConfig(dir / "beyond.yaml", environmentVariables());
  SweepOptions options;
  options.out_dir = dir / "out";
  std::vector<std::string> notes;
  options.on_note = [&](const std::string& n) { notes.push_back(n); };
  const SweepOutcome out = runSweep(config, options);
  EXPECT_EQ(out.progress.done, 1u);  // 2 agents; 5 and 9 are beyond the scenario's 3
  EXPECT_EQ(out.progress.capped, 1u);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("not run with 5, 9 agents: " + (dir / "empty-6-6-random-1.scen") +
                          " has only 3"),
            std::string::npos)
      << notes[0];
}

TEST_F(SweepRunnerTest, ResumesAfterSigkillWithoutDuplicateOrPartialRows) {
  const int before = interruptAndResume("killed", SIGKILL, 20);
  EXPECT_LT(before, int(whole_.size()));
  EXPECT_EQ(outcomes(*dir_ / "killed/results.csv"), whole_);
}

TEST_F(SweepRunnerTest, ResumesAfterSigint) {
  const int before = interruptAndResume("interrupted", SIGINT, 30);
  EXPECT_LT(before, int(whole_.size()));
  EXPECT_EQ(outcomes(*dir_ / "interrupted/results.csv"), whole_);
}

TEST_F(SweepRunnerTest, ShardsMergeToTheSameRowsAsOneRun) {
  std::vector<std::string> merge = {"merge", *dir_ / "merged.csv"};
  std::map<std::string, std::string> union_of_shards;
  for (int i = 1; i <= 3; ++i) {
    const std::string out = *dir_ / ("shard" + std::to_string(i));
    ASSERT_EQ(testing::runCli({"experiment", *dir_ / "sweep.yaml", "--out", out, "--shard",
                               std::to_string(i) + "/3", "--jobs", "2"},
                              out + ".log"),
              0)
        << testing::slurp(out + ".log");
    for (const auto& kv : outcomes(out + "/results.csv")) {
      EXPECT_TRUE(union_of_shards.insert(kv).second) << "in two shards: " << kv.first;
    }
    merge.push_back(out + "/results.csv");
  }
  merge.push_back(*dir_ / "whole/results.csv");  // duplicates of every row: dropped
  ASSERT_EQ(testing::runCli(merge, *dir_ / "merge.log"), 0) << testing::slurp(*dir_ / "merge.log");
  EXPECT_EQ(union_of_shards, whole_);
  EXPECT_EQ(outcomes(*dir_ / "merged.csv"), whole_);
  // Rows come out sorted by key: the same order whatever the shards' timing.
  const CsvTable merged = readCsv(*dir_ / "merged.csv");
  EXPECT_EQ(merged.rows.front()[0], "empty-10-10");
  EXPECT_EQ(merged.rows.front()[4], "2");
}

TEST_F(SweepRunnerTest, OutOfMemoryChildrenAreRecordedAndTheSweepGoesOn) {
  const ScratchDir dir("oom");
  MapGenParams p;
  p.kind = MapKind::Random;
  testing::writeMap(dir.path(), "random-32-32-20", p, 2, 50);
  testing::spit(dir / "oom.yaml",
                "maps: [.]\nscenarios: {dir: ., ids: [1, 2]}\nresolutions: [2]\n"
                "solvers: [cbs]\nagents: [50]\ntime_limit: 5\nmemory_limit_mb: 1\n");
  ASSERT_EQ(testing::runCli({"experiment", dir / "oom.yaml", "--out", dir / "out"}, dir / "log"), 0)
      << testing::slurp(dir / "log");
  const auto rows = outcomes(dir / "out/results.csv");
  ASSERT_EQ(rows.size(), 2u);
  for (const auto& [key, outcome] : rows) EXPECT_EQ(outcome, "out_of_memory ") << key;
  EXPECT_NE(testing::slurp(dir / "log").find("out of memory"), std::string::npos);
}

/// The outcome of a child running `work` for a dummy task, waiting at most `kill_after` s.
InstanceOutcome outcomeOf(const std::function<std::string()>& work, double kill_after = 30) {
  static const Series series = [] {
    Series s;
    s.map_name = "m";
    s.solver = "cbs";
    return s;
  }();
  InstanceTask task;
  task.series = &series;
  task.agents = 4;
  ChildProcess child(work);
  while (!child.pump()) {
    if (child.elapsed() > kill_after) child.kill();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return childOutcome(task, child.result());
}

TEST(ChildProcess, CrashesKillsAndResultsBecomeRows) {
  EXPECT_EQ(outcomeOf([]() -> std::string {
              std::raise(SIGSEGV);
              return {};
            }).row.status,
            "crash");
  EXPECT_EQ(outcomeOf([]() -> std::string { std::abort(); }).row.status, "crash");
  const InstanceOutcome killed = outcomeOf(
      []() -> std::string {
        std::this_thread::sleep_for(std::chrono::seconds(30));
        return {};
      },
      0.2);
  EXPECT_EQ(killed.row.status, "killed");
  EXPECT_GE(killed.row.time_s, 0.2);
  EXPECT_EQ(outcomeOf([]() -> std::string {
              std::raise(SIGKILL);
              return {};
            }).row.status,
            "out_of_memory");
  EXPECT_EQ(outcomeOf([] { return std::string("garbage"); }).row.status, "crash");
  InstanceOutcome sent;
  sent.row.map_name = "m";
  sent.row.agents = 4;  // rows always carry their agent count (>= 1)
  sent.row.status = "solved";
  sent.row.cost = 3.5;
  sent.message = "hello";
  const InstanceOutcome got = outcomeOf([sent] { return encodeOutcome(sent); });
  EXPECT_EQ(got.row.status, "solved");
  EXPECT_EQ(got.row.cost, std::optional<double>(3.5));
  EXPECT_EQ(got.message, "hello");
  EXPECT_GT(got.row.peak_rss_mb, 0.0);
}

TEST(ChildProcess, AddressSpaceLimitTurnsIntoBadAlloc) {
  const InstanceOutcome out = outcomeOf([] {
    AddressSpaceLimit limit(std::size_t(64) << 20);
    bool failed = false;
    try {
      std::vector<char> big(std::size_t(256) << 20, 1);
    } catch (const std::bad_alloc&) {
      failed = true;
    }
    limit.release();
    InstanceOutcome o;
    o.row.agents = 4;
    o.row.status = failed ? "out_of_memory" : "solved";
    return encodeOutcome(o);
  });
  EXPECT_EQ(out.row.status, "out_of_memory");
}

}  // namespace
}  // namespace mrmp
