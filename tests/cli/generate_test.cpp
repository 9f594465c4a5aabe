// Runs the built `mrmp generate` and checks its exit codes and files.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "cli_fixture.hpp"
#include "envs/movingai.hpp"

namespace mrmp {
namespace {

namespace fs = std::filesystem;

using GenerateCli = testing::CliTest;

TEST_F(GenerateCli, EveryMapKind) {
  const char* kinds[] = {"empty", "random", "room", "maze"};
  for (const char* kind : kinds) {
    const std::string file = path(std::string(kind) + ".map");
    ASSERT_EQ(run(std::string("generate map --kind ") + kind +
                  " --width 24 --height 18 --obstacles 25 --room-size 4 --corridor-width 2 "
                  "--seed 3 --out '" +
                  file + "'"),
              0)
        << err();
    EXPECT_NE(out().find(file), std::string::npos) << out();
    const std::string said = out();
    EXPECT_EQ(std::count(said.begin(), said.end(), '\n'), 1) << said;
    EXPECT_TRUE(err().empty()) << err();
    const GridMap map = loadMovingAiMap(file);
    EXPECT_EQ(map.width(), 24);
    EXPECT_EQ(map.height(), 18);
  }
  const GridMap random = loadMovingAiMap(path("random.map"));
  EXPECT_EQ(random.numPassable(), 24u * 18u - 108u);  // 25% of 432
}

TEST_F(GenerateCli, ScenarioForGeneratedMap) {
  ASSERT_EQ(run("generate map --kind random --width 32 --height 32 --seed 2 --out '" +
                path("r.map") + "'"),
            0)
      << err();
  ASSERT_EQ(run("generate scen --map '" + path("r.map") + "' --agents 25 --seed 4 --out '" +
                path("r.scen") + "'"),
            0)
      << err();
  EXPECT_NE(out().find(path("r.scen")), std::string::npos) << out();
  const GridMap map = loadMovingAiMap(path("r.map"));
  const Scenario scen = loadMovingAiScenario(path("r.scen"));
  ASSERT_EQ(scen.entries.size(), 25u);
  EXPECT_EQ(scen.entries[0].map, "r.map");
  EXPECT_EQ(scenarioAgents(scen, map, 25).size(), 25u);
}

TEST_F(GenerateCli, SameSeedSameBytes) {
  const std::string map_args = "generate map --kind maze --width 40 --height 30 --seed 8 --out ";
  ASSERT_EQ(run(map_args + "'" + path("a.map") + "'"), 0) << err();
  ASSERT_EQ(run(map_args + "'" + path("b.map") + "'"), 0) << err();
  EXPECT_EQ(slurp(path("a.map")), slurp(path("b.map")));
  const std::string scen_args = "generate scen --map '" + path("a.map") + "' --agents 30 --seed 8 ";
  ASSERT_EQ(run(scen_args + "--out '" + path("a.scen") + "'"), 0) << err();
  ASSERT_EQ(run(scen_args + "--out '" + path("b.scen") + "'"), 0) << err();
  EXPECT_FALSE(slurp(path("a.scen")).empty());
  EXPECT_EQ(slurp(path("a.scen")), slurp(path("b.scen")));
  ASSERT_EQ(
      run("generate map --kind maze --width 40 --height 30 --seed 9 --out '" + path("c.map") + "'"),
      0);
  EXPECT_NE(slurp(path("a.map")), slurp(path("c.map")));
}

TEST_F(GenerateCli, BadInputExitsWithTwo) {
  EXPECT_EQ(run("generate map --kind bogus --width 8 --height 8 --out '" + path("x.map") + "'"), 2);
  EXPECT_NE(err().find("bogus"), std::string::npos) << err();
  EXPECT_EQ(run("generate map --kind empty --width 8 --height 8"), 2);
  EXPECT_NE(err().find("--out"), std::string::npos) << err();
  EXPECT_EQ(run("generate map --kind random --width 8 --height 8 --obstacles 95 --out '" +
                path("x.map") + "'"),
            2);
  EXPECT_EQ(run("generate map --kind empty --width 1 --height 8 --out '" + path("x.map") + "'"), 2);
  EXPECT_EQ(run("generate"), 2);
  EXPECT_FALSE(fs::exists(path("x.map")));

  ASSERT_EQ(run("generate map --kind empty --width 4 --height 4 --out '" + path("e.map") + "'"), 0);
  EXPECT_EQ(
      run("generate scen --map '" + path("e.map") + "' --agents 0 --out '" + path("e.scen") + "'"),
      2);
  EXPECT_EQ(
      run("generate scen --map '" + path("e.map") + "' --agents 17 --out '" + path("e.scen") + "'"),
      2);
  EXPECT_EQ(run("generate scen --map '" + path("missing.map") + "' --agents 1 --out '" +
                path("e.scen") + "'"),
            2);
  EXPECT_NE(err().find("missing.map"), std::string::npos) << err();
  EXPECT_FALSE(fs::exists(path("e.scen")));
  // One line on stderr.
  const std::string message = err();
  EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1) << message;
}

TEST_F(GenerateCli, HelpForEverySubcommand) {
  EXPECT_EQ(run("generate --help"), 0);
  EXPECT_NE(out().find("scen"), std::string::npos);
  EXPECT_EQ(run("generate map --help"), 0);
  EXPECT_NE(out().find("--corridor-width"), std::string::npos);
  EXPECT_EQ(run("generate scen --help"), 0);
  EXPECT_NE(out().find("--agents"), std::string::npos);
}

}  // namespace
}  // namespace mrmp
