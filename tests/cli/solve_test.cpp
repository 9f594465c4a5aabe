// Runs the built `mrmp solve`, `validate` and `roadmap` on the bundled data: exit codes, JSON
// keys, plan files, and one-line errors for bad input.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>

#include "cli_fixture.hpp"

namespace mrmp {
namespace {

using SolveCli = testing::CliTest;

std::string data(const std::string& name) {
  return "'" + (testing::dataDir() / name).string() + "'";
}

// Exactly one line on stderr, naming `needle`.
void expectOneLineError(const std::string& err, const std::string& needle) {
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find(needle), std::string::npos) << err;
}

TEST_F(SolveCli, SolvesWritesAPlanAndValidatesIt) {
  for (const char* solver : {"cbs", "cbswp", "pbs", "pp"}) {
    SCOPED_TRACE(solver);
    ASSERT_EQ(run("solve -m " + data("open-4x4.map") + " -a " + data("open-4x4.scen") +
                  " -k 4 -r 2 -t 10 --json -s " + solver + " -o '" + path("plan.json") + "'"),
              0)
        << err();
    const auto j = nlohmann::json::parse(out());
    for (const char* key : {"solved", "status", "soc", "soc_steps", "makespan", "runtime_s",
                            "hl_expanded", "hl_generated", "valid"}) {
      EXPECT_TRUE(j.contains(key)) << key;
    }
    EXPECT_TRUE(j["solved"].get<bool>());
    EXPECT_EQ(j["status"], "solved");
    EXPECT_TRUE(j["valid"].get<bool>());
    EXPECT_DOUBLE_EQ(j["soc"].get<double>(), j["soc_steps"].get<double>() / 2);
    const auto plan = nlohmann::json::parse(slurp(path("plan.json")));
    ASSERT_EQ(plan["agents"].size(), 4u);
    EXPECT_TRUE(plan["agents"][0]["steps"][0].contains("x"));
    EXPECT_EQ(run("validate -m " + data("open-4x4.map") + " -a " + data("open-4x4.scen") +
                  " -k 4 -r 2 --plan '" + path("plan.json") + "'"),
              0)
        << out() << err();
  }
}

TEST_F(SolveCli, ValidateNamesTheFirstViolation) {
  ASSERT_EQ(run("solve -m " + data("open-4x4.map") + " -a " + data("open-4x4.scen") +
                " -k 4 -t 10 -o '" + path("plan.json") + "'"),
            0)
      << err();
  // Make agent 1 copy agent 0's path: it no longer starts at its start.
  auto plan = nlohmann::json::parse(slurp(path("plan.json")));
  plan["agents"][1]["steps"] = plan["agents"][0]["steps"];
  std::ofstream(path("bad.json")) << plan.dump();
  EXPECT_EQ(run("validate -m " + data("open-4x4.map") + " -a " + data("open-4x4.scen") +
                " -k 4 --plan '" + path("bad.json") + "'"),
            1);
  EXPECT_NE(out().find("agent 1"), std::string::npos) << out();
  // Wrong agent count: bad input.
  EXPECT_EQ(run("validate -m " + data("open-4x4.map") + " -a " + data("open-4x4.scen") +
                " -k 3 --plan '" + path("plan.json") + "'"),
            2);
  expectOneLineError(err(), "plan.json");
}

TEST_F(SolveCli, IncompleteSolversExhaustWhereCbsSolves) {
  // No total priority order solves the swap in a corridor with a pocket in its middle.
  const std::string instance =
      "solve -m " + data("pocket-3x2.map") + " -a " + data("pocket-swap.scen") + " -k 2 -t 10 ";
  ASSERT_EQ(run(instance + "-s cbs --json"), 0) << err();
  EXPECT_EQ(nlohmann::json::parse(out())["status"], "solved");
  EXPECT_TRUE(nlohmann::json::parse(out())["valid"].get<bool>());
  for (const char* solver : {"cbswp", "pbs", "pp"}) {
    SCOPED_TRACE(solver);
    EXPECT_EQ(run(instance + "--json -s " + std::string(solver)), 1) << err();
    const auto j = nlohmann::json::parse(out());
    EXPECT_EQ(j["status"], "exhausted");
    EXPECT_FALSE(j["solved"].get<bool>());
    EXPECT_EQ(run(instance + "-s " + std::string(solver)), 1);
    EXPECT_NE(out().find("exhausted"), std::string::npos) << out();
  }
}

TEST_F(SolveCli, CbshSolvesAtTheCostOfCbsAndSweepsRecordItsParameters) {
  const std::string instance = "solve -m " + data("open-4x4.map") + " -a " + data("open-4x4.scen") +
                               " -k 4 -r 2 -t 10 --json ";
  ASSERT_EQ(run(instance + "-s cbs"), 0) << err();
  const double cbs_soc = nlohmann::json::parse(out())["soc"].get<double>();
  ASSERT_EQ(run(instance + "-s cbsh"), 0) << err();
  auto j = nlohmann::json::parse(out());
  EXPECT_TRUE(j["valid"].get<bool>());
  EXPECT_EQ(j["soc"].get<double>(), cbs_soc);
  EXPECT_EQ(j["params"]["heuristic"], "wdg");
  EXPECT_EQ(j["params"]["bypass"], "true");
  ASSERT_EQ(run(instance + "-s cbs -p heuristic=cg -p prioritize_conflicts=true"), 0) << err();
  j = nlohmann::json::parse(out());
  EXPECT_EQ(j["soc"].get<double>(), cbs_soc);
  EXPECT_EQ(j["params"]["heuristic"], "cg");
  EXPECT_EQ(run(instance + "-s cbs -p heuristic=wdgx"), 2);
  expectOneLineError(err(), "heuristic");
  // A sweep with solvers: [cbsh] records the solver and its parameters in every row.
  std::ofstream(path("open-4x4.map")) << slurp((testing::dataDir() / "open-4x4.map").string());
  std::ofstream(path("open-4x4-random-1.scen"))
      << slurp((testing::dataDir() / "open-4x4.scen").string());
  std::ofstream(path("sweep.yaml")) << "name: cbsh\nmaps: ['" << path("open-4x4.map")
                                    << "']\nscenarios: {dir: '" << path("") << "', ids: [1]}\n"
                                    << "resolutions: [1]\nsolvers: [cbsh]\n"
                                    << "agents: {start: 2, step: 2, max: 4}\ntime_limit: 10\n";
  ASSERT_EQ(run("experiment '" + path("sweep.yaml") + "' --jobs 1 --out '" + path("out") + "'"), 0)
      << err();
  const std::string rows = slurp(path("out/results.csv"));
  EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), 3) << rows;
  EXPECT_NE(rows.find(",cbsh,2,"), std::string::npos) << rows;
  EXPECT_NE(rows.find(",cbsh,4,"), std::string::npos) << rows;
  EXPECT_NE(rows.find("prioritize_conflicts=true;bypass=true;heuristic=wdg"), std::string::npos)
      << rows;
}

TEST_F(SolveCli, UnsolvedWithinTheLimitsExitsOne) {
  // Two agents swapping the ends of a corridor: no solution; CBS runs into its time limit.
  EXPECT_EQ(run("solve -m " + data("corridor-1x6.map") + " -a " + data("swap.scen") +
                " -k 2 -t 0.5 --json"),
            1);
  const auto j = nlohmann::json::parse(out());
  EXPECT_FALSE(j["solved"].get<bool>());
  EXPECT_EQ(j["status"], "timeout");
  // PP tries its order and gives up: that proves nothing, so it is not "infeasible".
  EXPECT_EQ(run("solve -m " + data("corridor-1x6.map") + " -a " + data("swap.scen") +
                " -k 2 -s pp --json"),
            1);
  EXPECT_EQ(nlohmann::json::parse(out())["status"], "exhausted");
  EXPECT_EQ(run("solve -m " + data("corridor-1x6.map") + " -a " + data("swap.scen") +
                " -k 2 --node-limit 20 --json"),
            1);
  EXPECT_EQ(nlohmann::json::parse(out())["status"], "node_limit");
}

TEST_F(SolveCli, CtrlCStopsASolveCleanly) {
  // An unsolvable instance with a long time limit, interrupted after half a second.
  const std::string cli = testing::cliPath().string();
  const std::string map = (testing::dataDir() / "corridor-1x6.map").string();
  const std::string scen = (testing::dataDir() / "swap.scen").string();
  const std::string out_file = path("stdout");
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    if (!std::freopen(out_file.c_str(), "w", stdout)) _exit(99);
    execl(cli.c_str(), cli.c_str(), "solve", "-m", map.c_str(), "-a", scen.c_str(), "-k", "2", "-t",
          "600", "--json", static_cast<char*>(nullptr));
    _exit(98);
  }
  usleep(500000);
  kill(pid, SIGINT);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  const auto j = nlohmann::json::parse(out());
  EXPECT_EQ(j["status"], "interrupted");
  EXPECT_LT(j["runtime_s"].get<double>(), 5.0);
}

TEST_F(SolveCli, BadInputIsOneLineAndExitCodeTwo) {
  // Missing file.
  EXPECT_EQ(run("solve -m '" + path("nope.map") + "' -a " + data("swap.scen") + " -k 1"), 2);
  expectOneLineError(err(), "nope.map");
  // More agents than the scenario has.
  EXPECT_EQ(run("solve -m " + data("corridor-1x6.map") + " -a " + data("swap.scen") + " -k 5"), 2);
  expectOneLineError(err(), "swap.scen");
  // A scenario for another map.
  EXPECT_EQ(run("solve -m " + data("open-4x4.map") + " -a " + data("swap.scen") + " -k 1"), 2);
  expectOneLineError(err(), "swap.scen");
  // Start on an obstacle, duplicate starts, unreachable goal: named by scenario line.
  std::ofstream(path("bad.scen")) << "version 1\n"
                                  << "0\tblocked.map\t5\t5\t1\t0\t4\t4\t1\n";
  EXPECT_EQ(run("solve -m " + data("blocked.map") + " -a '" + path("bad.scen") + "' -k 1"), 2);
  expectOneLineError(err(), "bad.scen:2");
  std::ofstream(path("dup.scen")) << "version 1\n"
                                  << "0\tblocked.map\t5\t5\t4\t4\t2\t3\t1\n"
                                  << "0\tblocked.map\t5\t5\t4\t4\t3\t3\t1\n";
  EXPECT_EQ(run("solve -m " + data("blocked.map") + " -a '" + path("dup.scen") + "' -k 2"), 2);
  expectOneLineError(err(), "dup.scen:3");
  std::ofstream(path("iso.scen")) << "version 1\n"
                                  << "0\tblocked.map\t5\t5\t0\t0\t4\t4\t1\n";
  EXPECT_EQ(run("solve -m " + data("blocked.map") + " -a '" + path("iso.scen") + "' -k 1"), 2);
  expectOneLineError(err(), "iso.scen:2");
  // Unknown solver, bad parameter, bad resolution.
  EXPECT_EQ(
      run("solve -m " + data("open-4x4.map") + " -a " + data("open-4x4.scen") + " -k 2 -s astar"),
      2);
  EXPECT_EQ(
      run("solve -m " + data("open-4x4.map") + " -a " + data("open-4x4.scen") + " -k 2 -p bogus=1"),
      2);
  expectOneLineError(err(), "bogus");
  EXPECT_EQ(run("solve -m " + data("open-4x4.map") + " -a " + data("open-4x4.scen") + " -k 2 -r 0"),
            2);
}

TEST_F(SolveCli, RoadmapReportsSizes) {
  ASSERT_EQ(run("roadmap --map " + data("open-4x4.map") + " -r 4 --json"), 0) << err();
  const auto j = nlohmann::json::parse(out());
  EXPECT_EQ(j["vertices"], 13 * 13);
  EXPECT_EQ(j["edges"], 2 * 13 * 12);
  EXPECT_EQ(run("roadmap --map " + data("truncated.map")), 2);
  expectOneLineError(err(), "truncated.map:");
  for (const char* sub :
       {"roadmap", "solve", "validate", "generate", "experiment", "report", "merge"}) {
    EXPECT_EQ(run(std::string(sub) + " --help"), 0) << sub;
  }
}

}  // namespace
}  // namespace mrmp
