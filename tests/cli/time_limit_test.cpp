// `mrmp solve -t` bounds the whole command, setup included: on a 256 x 256 map at r = 8 the
// roadmap, components and conflict tables alone take seconds, yet the command ends within the
// limit plus a margin with status timeout (exit 1, JSON printed); Ctrl-C during that setup ends
// it quickly with status interrupted.
//
// Margins are generous so that a loaded 2-core CI machine passes: the whole process (start,
// setup up to the next check, printing) must end within limit + 1.5 s, and within 1.5 s of a
// SIGINT. The checks run every lattice row (a few hundred microseconds apart here), so an
// unloaded machine ends within a few tens of milliseconds of the limit.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>

#include "cli_fixture.hpp"

namespace mrmp {
namespace {

constexpr double kLimit = 0.5;   // seconds given with -t
constexpr double kMargin = 1.5;  // seconds allowed beyond it (or beyond a SIGINT)

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

class TimeLimitCli : public testing::CliTest {
 protected:
  // A 256 x 256 map with 10% obstacles and a 10-agent scenario in the test's folder.
  void SetUp() override {
    CliTest::SetUp();
    ASSERT_EQ(run("generate map --kind random --width 256 --height 256 --obstacles 10 --seed 1 "
                  "--out '" +
                  path("big.map") + "'"),
              0)
        << err();
    ASSERT_EQ(run("generate scen --map '" + path("big.map") + "' --agents 10 --seed 1 --out '" +
                  path("big.scen") + "'"),
              0)
        << err();
  }

  std::string bigInstance() const {
    return "-m '" + path("big.map") + "' -a '" + path("big.scen") + "' -k 10 -r 8";
  }
};

TEST_F(TimeLimitCli, SetupOverTheLimitEndsWithinItAsATimeout) {
  const auto t0 = Clock::now();
  const int code = run("solve " + bigInstance() + " -t " + std::to_string(kLimit) + " --json");
  const double wall = secondsSince(t0);
  ASSERT_EQ(code, 1) << err();
  const auto j = nlohmann::json::parse(out());
  EXPECT_EQ(j["status"], "timeout");
  EXPECT_FALSE(j["solved"].get<bool>());
  // Stopped before the search: the setup alone took longer than the limit.
  EXPECT_EQ(j["stopped_in"], "setup");
  EXPECT_FALSE(j["stopped_at"].get<std::string>().empty());
  EXPECT_EQ(j["runtime_s"].get<double>(), 0.0);
  EXPECT_EQ(j["ll_searches"].get<int>(), 0);
  EXPECT_TRUE(j["vertices"].is_null());  // never a made-up size
  EXPECT_EQ(j["agents"].get<int>(), 10);
  EXPECT_EQ(j["resolution"].get<int>(), 8);
  EXPECT_EQ(j["time_limit_s"].get<double>(), kLimit);
  const double setup = j["setup_s"].get<double>();
  const double total = j["total_s"].get<double>();
  EXPECT_GE(setup, kLimit);
  EXPECT_LE(setup, total);
  EXPECT_LT(total, kLimit + kMargin);
  EXPECT_LT(wall, kLimit + kMargin);
}

TEST_F(TimeLimitCli, TextOutputNamesTheSetupStep) {
  EXPECT_EQ(run("solve " + bigInstance() + " -t " + std::to_string(kLimit)), 1) << err();
  EXPECT_NE(out().find("timeout (during setup: "), std::string::npos) << out();
  EXPECT_NE(out().find("total "), std::string::npos) << out();
}

// Whether process `pid` has a handler for SIGINT (the SigCgt mask of /proc/<pid>/status).
bool catchesSigint(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("SigCgt:", 0) == 0) {
      const unsigned long long mask = std::stoull(line.substr(7), nullptr, 16);
      return (mask >> (SIGINT - 1)) & 1ULL;
    }
  }
  return false;
}

TEST_F(TimeLimitCli, CtrlCDuringSetupEndsQuickly) {
  const std::string cli = testing::cliPath().string();
  const std::string map = path("big.map"), scen = path("big.scen");
  const std::string out_file = path("stdout");
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    if (!std::freopen(out_file.c_str(), "w", stdout)) _exit(99);
    execl(cli.c_str(), cli.c_str(), "solve", "-m", map.c_str(), "-a", scen.c_str(), "-k", "10",
          "-r", "8", "-t", "600", "--json", static_cast<char*>(nullptr));
    _exit(98);
  }
  // Signal only once the process has installed its SIGINT handler (SigCgt in /proc), then a
  // little later: well inside the setup, which takes seconds at r = 8.
  for (int i = 0; i < 1000 && !catchesSigint(pid); ++i) usleep(10000);
  usleep(100000);
  kill(pid, SIGINT);
  const auto t0 = Clock::now();
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  const double after_signal = secondsSince(t0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  const auto j = nlohmann::json::parse(out());
  EXPECT_EQ(j["status"], "interrupted");
  EXPECT_EQ(j["stopped_in"], "setup");
  EXPECT_LT(after_signal, kMargin);
}

TEST_F(TimeLimitCli, ProblemFileSetupIsBoundedToo) {
  // Loading the warehouse (URDF robots, PRMs, conflict tables) takes far longer than 1 ms.
  const std::string problem =
      (std::filesystem::path(MRMP_SOURCE_DIR) / "examples" / "problems" / "warehouse.yaml")
          .string();
  ASSERT_EQ(run("solve --problem '" + problem + "' -t 0.001 --json"), 1) << err();
  const auto j = nlohmann::json::parse(out());
  EXPECT_EQ(j["status"], "timeout");
  EXPECT_EQ(j["stopped_in"], "setup");
  EXPECT_TRUE(j["problem"].is_string());
  EXPECT_TRUE(j["agents"].is_null());
  EXPECT_LT(j["total_s"].get<double>(), 0.001 + kMargin);
}

TEST_F(TimeLimitCli, SolvedRunsReportSetupSearchAndTotal) {
  ASSERT_EQ(run("solve -m '" + (testing::dataDir() / "open-4x4.map").string() + "' -a '" +
                (testing::dataDir() / "open-4x4.scen").string() + "' -k 2 -t 10 --json"),
            0)
      << err();
  const auto j = nlohmann::json::parse(out());
  EXPECT_FALSE(j.contains("stopped_in"));
  const double setup = j["setup_s"].get<double>(), runtime = j["runtime_s"].get<double>();
  EXPECT_GT(setup, 0.0);
  EXPECT_GE(j["total_s"].get<double>(), setup + runtime);
}

}  // namespace
}  // namespace mrmp
