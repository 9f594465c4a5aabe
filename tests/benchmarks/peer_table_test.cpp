// benchmarks/peer_table on a tiny MovingAI folder written by the test: the table's header and
// cells (largest k solved, median over scenarios, '+' when capped), the issue's reference rows,
// the CSV rows, and bad options as one-line errors with exit code 2.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "program_test.hpp"

namespace {

namespace fs = std::filesystem;

class PeerTableTest : public mrmp::testing::ProgramTest {
 protected:
  PeerTableTest() : ProgramTest("peer_table") {}
  void SetUp() override {
    ProgramTest::SetUp();
    fs::create_directories(dir_ / "maps");
    fs::create_directories(dir_ / "scen-random");
    // 8 x 4: columns 0-5 open, column 6 a wall, column 7 a pocket no agent can reach.
    writeMap("tiny", 8, 4, "......@.");
    // Scenario 1: 8 agents, each two cells down its column (no conflicts): every k solves.
    std::string s1 = "version 1\n";
    for (int y = 0; y < 2; ++y) {
      for (int x = 0; x < 4; ++x) s1 += entry("tiny", 8, 4, x, y, x, y + 2);
    }
    write("scen-random/tiny-random-1.scen", s1);
    // Scenario 2: agents 1-4 as above, agent 5's goal is in the pocket: k = 8 cannot be solved.
    std::string s2 = "version 1\n";
    for (int x = 0; x < 4; ++x) s2 += entry("tiny", 8, 4, x, 0, x, 2);
    s2 += entry("tiny", 8, 4, 0, 1, 7, 0);
    for (int x = 1; x < 4; ++x) s2 += entry("tiny", 8, 4, x, 1, x, 3);
    write("scen-random/tiny-random-2.scen", s2);
  }
  static std::string entry(const std::string& map, int w, int h, int sx, int sy, int gx, int gy) {
    return "0\t" + map + ".map\t" + std::to_string(w) + "\t" + std::to_string(h) + "\t" +
           std::to_string(sx) + "\t" + std::to_string(sy) + "\t" + std::to_string(gx) + "\t" +
           std::to_string(gy) + "\t2\n";
  }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
  }
  void writeMap(const std::string& name, int w, int h, const std::string& row) const {
    std::string text =
        "type octile\nheight " + std::to_string(h) + "\nwidth " + std::to_string(w) + "\nmap\n";
    for (int y = 0; y < h; ++y) text += row + "\n";
    write("maps/" + name + ".map", text);
  }

  /// Runs `peer_table --movingai <dir> <args>`; returns the exit code.
  int run(const std::string& args) {
    return runProgram(MRMP_PEER_TABLE, "--movingai '" + dir_.string() + "' " + args);
  }
};

TEST_F(PeerTableTest, PrintsTheMedianOfTheLargestKSolvedPerSolverAndMap) {
  ASSERT_EQ(run("--maps tiny --scenarios 1-2 --solvers 'cbs;pbs' --time-limit 1 --max-k 8 --csv " +
                path("rows.csv")),
            0)
      << err();
  const std::string o = out();
  EXPECT_NE(o.find("load average"), std::string::npos) << o;
  EXPECT_NE(o.find("| solver | tiny |\n|---|---|\n"), std::string::npos) << o;
  // Scenario 1 solves k = 4 and 8 (the cap), scenario 2 fails at 8: median 6, a lower bound.
  EXPECT_NE(o.find("| cbs | 6+ |\n"), std::string::npos) << o;
  EXPECT_NE(o.find("| pbs | 6+ |\n"), std::string::npos) << o;
  EXPECT_NE(o.find("cbs tiny scen 2: 4, k=8: "), std::string::npos) << o;
  EXPECT_NE(o.find("pbs tiny scen 1: 8 (every k tried solved)"), std::string::npos) << o;
  // No reference figures for maps the issue has none for.
  EXPECT_EQ(o.find("issue 13 figures"), std::string::npos) << o;
  // One CSV row per (solver, map, scenario, k): 2 solvers x 2 scenarios x k = 4, 8.
  const std::string csv = slurp(path("rows.csv"));
  EXPECT_EQ(csv.rfind("config,solver,params,map,resolution,scenario,agents,status,", 0), 0u) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 9) << csv;
  EXPECT_NE(csv.find("cbs,cbs,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("pbs,pbs,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",tiny,1,2,4,solved,true,8,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",tiny,1,2,8,"), std::string::npos) << csv;
  EXPECT_EQ(csv.find(",tiny,1,2,8,solved,"), std::string::npos) << csv;
}

TEST_F(PeerTableTest, SameTableWithParallelJobs) {
  ASSERT_EQ(run("--maps tiny --scenarios 1,2 --solvers cbs --time-limit 1 --max-k 8 --jobs 2"), 0)
      << err();
  EXPECT_NE(out().find("| cbs | 6+ |\n"), std::string::npos) << out();
}

TEST_F(PeerTableTest, CpuClockGivesTheSameTableAndSaysSo) {
  ASSERT_EQ(run("--maps tiny --scenarios 1,2 --solvers cbs --time-limit 1 --max-k 8 --clock cpu"),
            0)
      << err();
  EXPECT_NE(out().find("| cbs | 6+ |\n"), std::string::npos) << out();
  EXPECT_NE(out().find("1 s of CPU time per instance"), std::string::npos) << out();
  ASSERT_EQ(run("--maps tiny --scenarios 1 --solvers cbs --time-limit 1 --max-k 4"), 0) << err();
  EXPECT_EQ(out().find("CPU time per instance"), std::string::npos) << out();
}

TEST_F(PeerTableTest, IssueFiguresAreReferenceRowsAtResolutionOne) {
  writeMap("empty-32-32", 32, 32, std::string(32, '.'));
  std::string scen = "version 1\n";
  for (int x = 0; x < 4; ++x) scen += entry("empty-32-32", 32, 32, x, 0, x, 5);
  write("scen-random/empty-32-32-random-1.scen", scen);
  ASSERT_EQ(run("--maps empty-32-32 --scenarios 1 --solvers cbs --time-limit 1 --max-k 8"), 0)
      << err();
  const std::string o = out();
  EXPECT_NE(o.find("| solver | empty |\n"), std::string::npos) << o;
  EXPECT_NE(o.find("| cbs | 4+ |\n"), std::string::npos) << o;
  EXPECT_NE(o.find("| CBSH2-RTC vanilla (issue 13 figures) | 48 |\n"), std::string::npos) << o;
  EXPECT_NE(o.find("| CBSH2-RTC default (issue 13 figures) | 100 |\n"), std::string::npos) << o;
  EXPECT_NE(o.find("| PBS, public code (issue 13 figures) | 300 |\n"), std::string::npos) << o;
  EXPECT_NE(o.find("NOT measured by this program"), std::string::npos) << o;
  // The issue's figures are for r = 1 only.
  ASSERT_EQ(run("--maps empty-32-32 --scenarios 1 --solvers cbs --time-limit 1 --max-k 4 "
                "--resolution 2"),
            0)
      << err();
  EXPECT_EQ(out().find("issue 13 figures"), std::string::npos) << out();
}

TEST_F(PeerTableTest, UnknownSolversAndParametersAreOneLineErrors) {
  // Checked before anything runs, even with scenarios that do not exist.
  EXPECT_EQ(run("--maps tiny --scenarios 1-9 --solvers 'cbs;nosuch'"), 2);
  EXPECT_TRUE(oneLineError("peer_table: --solvers: 'nosuch': unknown solver 'nosuch' (known: cbs"));
  EXPECT_EQ(run("--maps tiny --scenarios 1-9 --solvers 'cbs:no_such_key=1'"), 2);
  EXPECT_TRUE(oneLineError("peer_table: --solvers: 'cbs:no_such_key=1': "));
  EXPECT_TRUE(oneLineError("no_such_key"));
  EXPECT_EQ(run("--maps tiny --solvers 'cbs:sipp'"), 2);
  EXPECT_TRUE(oneLineError("'sipp' in 'cbs:sipp' is not key=value"));
  EXPECT_EQ(run("--maps tiny --solvers ';'"), 2);
  EXPECT_TRUE(oneLineError("--solvers: no solver given"));
  EXPECT_EQ(out(), "");
}

TEST_F(PeerTableTest, BadOptionsAndFilesAreOneLineErrors) {
  EXPECT_EQ(run("--maps tiny --bogus 1"), 2);
  EXPECT_TRUE(oneLineError("unknown option --bogus"));
  EXPECT_EQ(run("--maps tiny --jobs 0"), 2);
  EXPECT_TRUE(oneLineError("--jobs: expected a whole number in [1, 256] (got '0')"));
  EXPECT_EQ(run("--maps tiny --time-limit abc"), 2);
  EXPECT_TRUE(oneLineError("--time-limit: expected a number"));
  EXPECT_EQ(run("--maps tiny --max-k 2.5"), 2);
  EXPECT_TRUE(oneLineError("--max-k: expected a whole number"));
  EXPECT_EQ(run("--maps tiny --scenarios 3-1"), 2);
  EXPECT_TRUE(oneLineError("3-1"));
  EXPECT_EQ(run("--maps tiny --clock user"), 2);
  EXPECT_TRUE(oneLineError("--clock: 'user' is not wall or cpu"));
  EXPECT_EQ(run("--maps tiny --max-k"), 2);
  EXPECT_TRUE(oneLineError("--max-k: needs a value"));
  EXPECT_EQ(run("--maps nowhere --scenarios 1"), 2);
  EXPECT_TRUE(oneLineError("nowhere.map"));
  EXPECT_EQ(run("--maps tiny --scenarios 7"), 2);
  EXPECT_TRUE(oneLineError("tiny-random-7.scen"));
  EXPECT_EQ(out(), "");
}

}  // namespace
