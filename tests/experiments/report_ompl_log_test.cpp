// `mrmp report --format ompl-log`: the OMPL benchmark log, and Planner Arena's Debian script
// (ompl_benchmark_statistics, package ompl-demos) turning it into its SQLite database.

#include "mrmp/experiments/report_ompl_log.hpp"

#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "experiment_fixture.hpp"
#include "mrmp/error.hpp"
#include "mrmp/experiments/result_row.hpp"

namespace mrmp {
namespace {

using testing::ScratchDir;

/// CBS solves two instances and times out on one; PP solves one, has one solution found invalid
/// and crashes once. Time limit 30 s, seed 7, revision abc123, host node-1.
std::string results() {
  std::string csv;
  for (std::size_t i = 0; i < resultColumns().size(); ++i) {
    csv += (i ? "," : "") + resultColumns()[i];
  }
  csv += "\n";
  const char* const rows[] = {
      "open-5-4,1,1,cbs,2,0.25,6,3,5,solved,6,4,0,0,0,0,0,12.5,true,ll_max_expansions=0",
      "open-5-4,1,1,cbs,4,30,,900,1800,timeout,,,0,0,0,0,0,20,,ll_max_expansions=0",
      "open-5-4,2,1,cbs,2,0.5,6.5,4,9,solved,13,7,0,0,0,0,0,13,true,ll_max_expansions=0",
      "open-5-4,1,1,pp,2,0.01,7,1,1,solved,7,4,0,0,0,0,0,11,true,",
      "open-5-4,1,1,pp,4,0.02,9,1,1,solved,9,5,0,0,0,0,0,11,false,",
      "empty-8-8,1,3,pp,2,0.03,,0,0,crash,,,0,0,0,0,0,0,,",
  };
  for (const char* r : rows) {
    const std::string row(r);
    const std::string resolution = row.substr(row.find(',') + 1, 1);
    csv += row + ",7,30,midpoint,abc123,node-1,2024-05-01T12:00:00Z,grid,resolution=" + resolution +
           ",,,,\n";
  }
  return csv;
}

/// The Debian script: $MRMP_OMPL_BENCHMARK_STATISTICS, else ompl_benchmark_statistics in PATH.
std::string statisticsScript() {
  if (const char* env = std::getenv("MRMP_OMPL_BENCHMARK_STATISTICS"); env && *env) return env;
  const char* path = std::getenv("PATH");
  const std::string dirs = path ? path : "";
  std::size_t begin = 0;
  while (begin <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', begin), dirs.size());
    const std::string candidate = dirs.substr(begin, end - begin) + "/ompl_benchmark_statistics";
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    begin = end + 1;
  }
  return {};
}

TEST(OmplLog, WritesOmplsBenchmarkLogFormat) {
  const ScratchDir dir("ompl_format");
  testing::spit(dir / "results.csv", results());
  writeOmplBenchmarkLog(dir / "results.csv", dir / "bench.log");
  const std::string log = testing::slurp(dir / "bench.log");
  for (const char* line :
       {"mrmp version abc123\nExperiment results\n3 experiment properties\nmaps INTEGER = 2\n",
        "\nRunning on node-1\nStarting at 2024-05-01T12:00:00Z\n<<<|\n",
        "\n|>>>\n7 is the random seed\n30 seconds per run\n0 MB per run\n3 runs per planner\n",
        "\n2 planners\ncbs\n1 common properties\nll_max_expansions = 0\n12 properties for each "
        "run\ntime REAL\nsolved BOOLEAN\ncost REAL\nstatus ENUM\nmap ENUM\n",
        // time; solved; cost; status; map; r; scenario; agents; nodes; makespan; memory
        "\n0.25; 1; 6; 0; 1; 1; 1; 2; 3; 5; 4; 12.5; \n30; 0; ; 1; 1; 1; 1; 4; 900; 1800; ; 20; \n",
        "\npp\n0 common properties\n",
        // The invalid solution is not solved (status "invalid"), the crash has no cost.
        "\n0.02; 0; ; 10; 1; 1; 1; 4; 1; 1; 5; 11; \n0.03; 0; ; 7; 0; 1; 3; 2; 0; 0; ; 0; \n.\n"}) {
    EXPECT_NE(log.find(line), std::string::npos) << line << "\n---\n" << log;
  }
  EXPECT_NE(log.find("\nstatus|solved|timeout|infeasible|exhausted|node_limit|interrupted|error|"
                     "crash|killed|out_of_memory|invalid|unsolved\nmap|empty-8-8|open-5-4\n"),
            std::string::npos)
      << log;
  EXPECT_THROW(writeOmplBenchmarkLog(dir / "results.csv", dir / "no/such/dir/x.log"), InputError);
}

TEST(OmplLog, PlannerArenasScriptBuildsItsDatabaseFromOurLog) {
  const std::string script = statisticsScript();
  if (script.empty()) {
    GTEST_SKIP() << "ompl_benchmark_statistics not found (Debian package ompl-demos, or set "
                    "MRMP_OMPL_BENCHMARK_STATISTICS to Planner Arena's "
                    "ompl_benchmark_statistics.py)";
  }
  if (std::system("python3 -c 'import sqlite3' >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "python3 with sqlite3 not found";
  }
  const ScratchDir dir("ompl_db");
  testing::spit(dir / "results.csv", results());
  ASSERT_EQ(testing::runCli(
                {"report", dir / "results.csv", "--format", "ompl-log", "--out", dir / "bench.log"},
                dir / "cli.log"),
            0)
      << testing::slurp(dir / "cli.log");
  const std::string run = "'" + script + "' -d '" + (dir / "bench.db") + "' '" +
                          (dir / "bench.log") + "' >'" + (dir / "script.log") + "' 2>&1";
  ASSERT_EQ(std::system(run.c_str()), 0) << testing::slurp(dir / "script.log");
  testing::spit(dir / "query.py",
                "import sqlite3, sys\n"
                "c = sqlite3.connect(sys.argv[1])\n"
                "for r in c.execute('SELECT name, timelimit, hostname, seed, version, maps '\n"
                "                   'FROM experiments'):\n"
                "    print('experiment', *r)\n"
                "for r in c.execute('SELECT p.name, p.settings, count(*), sum(r.solved), '\n"
                "                   'sum(r.cost), sum(r.evaluated_nodes) FROM runs r JOIN '\n"
                "                   'plannerConfigs p ON r.plannerid = p.id GROUP BY p.name '\n"
                "                   'ORDER BY p.name'):\n"
                "    print('planner', *[repr(v) for v in r])\n"
                "for r in c.execute('SELECT p.name, e.description, m.description, r.agents, '\n"
                "                   'r.resolution FROM runs r JOIN plannerConfigs p ON '\n"
                "                   'r.plannerid = p.id JOIN enums e ON e.name = ? AND '\n"
                "                   'e.value = r.status JOIN enums m ON m.name = ? AND '\n"
                "                   'm.value = r.map ORDER BY r.id', ('status', 'map')):\n"
                "    print('run', *r)\n");
  const std::string query = "python3 '" + (dir / "query.py") + "' '" + (dir / "bench.db") + "' >'" +
                            (dir / "query.out") + "' 2>&1";
  ASSERT_EQ(std::system(query.c_str()), 0) << testing::slurp(dir / "query.out");
  EXPECT_EQ(testing::slurp(dir / "query.out"),
            "experiment results 30.0 node-1 7 mrmp abc123 2\n"
            "planner 'cbs' 'll_max_expansions = 0\\n;' 3 2 12.5 907\n"
            "planner 'pp' '' 3 1 7.0 2\n"
            "run cbs solved open-5-4 2 1\n"
            "run cbs timeout open-5-4 4 1\n"
            "run cbs solved open-5-4 2 2\n"
            "run pp solved open-5-4 2 1\n"
            "run pp invalid open-5-4 4 1\n"
            "run pp crash empty-8-8 2 1\n");
}

}  // namespace
}  // namespace mrmp
