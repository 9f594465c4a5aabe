// `mrmp solve --output-paths/--output-visualizer` and `mrmp validate --plan` on the files of
// CBSH2-RTC/EECBS and mapf-visualizer: round trips, colliding plans, malformed files.

#include <algorithm>
#include <fstream>
#include <string>

#include "cli_fixture.hpp"

namespace mrmp {
namespace {

using PlanFormatsCli = testing::CliTest;

std::string data(const std::string& name) {
  return "'" + (testing::dataDir() / name).string() + "'";
}

const std::string kInstance = "-m " + data("open-4x4.map") + " -a " + data("open-4x4.scen");

TEST_F(PlanFormatsCli, SolvedPlansRoundTripThroughBothFormats) {
  for (const char* r : {"1", "2"}) {
    SCOPED_TRACE(std::string("r=") + r);
    ASSERT_EQ(run("solve " + kInstance + " -k 4 -r " + r + " -t 10 -o '" + path("plan.json") +
                  "' --output-paths '" + path("paths.txt") + "' --output-visualizer '" +
                  path("vis.txt") + "'"),
              0)
        << err();
    EXPECT_EQ(slurp(path("paths.txt")).rfind("Agent 0: (0,0)->", 0), 0u)
        << slurp(path("paths.txt"));
    EXPECT_EQ(slurp(path("vis.txt")).rfind("agents=4\nmap_file=open-4x4.map\nsolver=cbs\n", 0), 0u)
        << slurp(path("vis.txt"));
    for (const char* file : {"plan.json", "paths.txt", "vis.txt"}) {
      EXPECT_EQ(run("validate " + kInstance + " -k 4 -r " + r + " --plan '" + path(file) + "'"), 0)
          << file << ": " << out() << err();
      EXPECT_EQ(out().rfind("valid: 4 agents", 0), 0u) << out();
    }
    EXPECT_EQ(run("validate " + kInstance + " -k 4 -r " + r + " --plan-format paths --plan '" +
                  path("paths.txt") + "'"),
              0)
        << err();
    // The wrong format named explicitly is bad input naming the file.
    EXPECT_EQ(run("validate " + kInstance + " -k 4 -r " + r + " --plan-format json --plan '" +
                  path("paths.txt") + "'"),
              2);
    EXPECT_NE(err().find("paths.txt"), std::string::npos) << err();
  }
}

// open-4x4.scen's first two agents: 0 from (0,0) to (3,3), 1 from (3,0) to (0,3) (x, y). Agent 1
// waits one step, then enters (x 2, y 0) at time 2, where agent 0 is at time 2.
const char* const kCollidingPaths =
    "Agent 0: (0,0)->(0,1)->(0,2)->(1,2)->(2,2)->(3,2)->(3,3)->\n"
    "Agent 1: (0,3)->(0,3)->(0,2)->(1,2)->(1,1)->(2,1)->(3,1)->(3,0)->\n";
const char* const kCollidingVisualizer =
    "agents=2\nmap_file=open-4x4.map\nsolver=hand\nsolved=1\nstarts=(0,0),(3,0),\n"
    "goals=(3,3),(0,3),\nsolution=\n"
    "0:(0,0),(3,0),\n1:(1,0),(3,0),\n2:(2,0),(2,0),\n3:(2,1),(2,1),\n4:(2,2),(1,1),\n"
    "5:(2,3),(1,2),\n6:(3,3),(1,3),\n7:(3,3),(0,3),\n";

TEST_F(PlanFormatsCli, HandEditedCollisionsAreInvalidWithTheConflictNamed) {
  for (const char* text : {kCollidingPaths, kCollidingVisualizer}) {
    std::ofstream(path("bad.txt")) << text;
    EXPECT_EQ(run("validate " + kInstance + " -k 2 --plan '" + path("bad.txt") + "'"), 1)
        << text << out() << err();
    EXPECT_EQ(out().rfind("invalid: ", 0), 0u) << out();
    EXPECT_NE(out().find("agent 0"), std::string::npos) << out();
    EXPECT_NE(out().find("agent 1"), std::string::npos) << out();
    EXPECT_NE(out().find("2"), std::string::npos) << out();
  }
}

TEST_F(PlanFormatsCli, MalformedFilesExitTwoNamingFileAndLine) {
  const struct {
    const char* text;
    const char* where;
  } cases[] = {
      {"Agent 1: (0,3)->\nAgent 0: (0,x)->\n", "bad.txt:2: "},
      {"agents=2\nsolution=\n0:(0,0),(3,0),\n1:(1,0),\n", "bad.txt:4: "},
      {"no plan here\n", "bad.txt:1: unknown plan format"},
  };
  for (const auto& c : cases) {
    std::ofstream(path("bad.txt")) << c.text;
    EXPECT_EQ(run("validate " + kInstance + " -k 2 --plan '" + path("bad.txt") + "'"), 2) << c.text;
    const std::string e = err();
    EXPECT_EQ(std::count(e.begin(), e.end(), '\n'), 1) << e;
    EXPECT_NE(e.find(c.where), std::string::npos) << e;
  }
}

using RoadmapFormatsCli = testing::CliTest;

TEST_F(RoadmapFormatsCli, GraphMlRoundTripsThroughTheCli) {
  ASSERT_EQ(run("roadmap -m " + data("open-4x4.map") + " -r 2 --json --save '" + path("a.roadmap") +
                "' --out '" + path("a.graphml") + "'"),
            0)
      << err();
  const std::string built = out();
  EXPECT_EQ(slurp(path("a.graphml")).rfind("<?xml", 0), 0u);
  // GraphML back to mrmp's format: byte for byte the roadmap written from the build.
  ASSERT_EQ(run("roadmap --load '" + path("a.graphml") + "' --out '" + path("b.roadmap") + "'"), 0)
      << err();
  EXPECT_EQ(slurp(path("b.roadmap")), slurp(path("a.roadmap")));
  ASSERT_EQ(run("roadmap --load '" + path("b.roadmap") + "' --json"), 0) << err();
  EXPECT_NE(out().find("\"vertices\":49"), std::string::npos) << out();
  EXPECT_NE(built.find("\"vertices\":49"), std::string::npos) << built;
  std::ofstream(path("bad.graphml")) << "<graphml>\n<graph edgedefault=\"undirected\">\n"
                                        "<node id=\"a\"/>\n</graph></graphml>\n";
  EXPECT_EQ(run("roadmap --load '" + path("bad.graphml") + "'"), 2);
  const std::string e = err();
  EXPECT_EQ(std::count(e.begin(), e.end(), '\n'), 1) << e;
  EXPECT_NE(e.find("bad.graphml:3: node \"a\" has no x"), std::string::npos) << e;
}

}  // namespace
}  // namespace mrmp
