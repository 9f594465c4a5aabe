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
#include "mrmp/envs/movingai.hpp"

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

std::string sourceFile(const std::string& relative) {
  return "'" + (fs::path(MRMP_SOURCE_DIR) / relative).string() + "'";
}

// Lines of `text` that start with `prefix`.
int countLines(const std::string& text, const std::string& prefix) {
  int n = 0;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    n += text.compare(at, prefix.size(), prefix) == 0;
    at = end + 1;
  }
  return n;
}

void expectSolvedAndValid(const std::string& json) {
  EXPECT_NE(json.find("\"status\":\"solved\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"valid\":true"), std::string::npos) << json;
}

TEST_F(GenerateCli, ProblemForAMixedTeamInTheWarehouseIsSolvedByCbs) {
  // Six robots of three kinds on PRMs in the bundled warehouse (bounds as in
  // examples/problems/warehouse.yaml). The seed is one CBS solves in well under a second here;
  // many random teams of this size take CBS far longer.
  const std::string args = "generate problem --workspace " + sourceFile("envs/data/warehouse.obj") +
                           " --bounds 0,0,10,10 --robots disc,car,square --count 6 --seed 6 "
                           "--vertices 60 --out ";
  ASSERT_EQ(run(args + "'" + path("w.yaml") + "'"), 0) << err();
  const std::string said = out();
  EXPECT_EQ(std::count(said.begin(), said.end(), '\n'), 1) << said;
  EXPECT_NE(said.find("6 robots of 3 types"), std::string::npos) << said;
  const std::string file = slurp(path("w.yaml"));
  EXPECT_EQ(countLines(file, "  - {name: \"disc-"), 2) << file;
  EXPECT_EQ(countLines(file, "  - {name: \"car-"), 2) << file;
  EXPECT_EQ(countLines(file, "  - {name: \"square-"), 2) << file;
  EXPECT_NE(file.find("  - {name: \"car-4\""), std::string::npos) << file;  // round-robin
  ASSERT_EQ(run(args + "'" + path("again.yaml") + "'"), 0) << err();
  EXPECT_EQ(slurp(path("again.yaml")), file);
  ASSERT_EQ(run("solve --problem '" + path("w.yaml") + "' -s cbs -t 60 --json"), 0)
      << err() << out();
  expectSolvedAndValid(out());
  EXPECT_NE(out().find("\"agents\":6"), std::string::npos) << out();
}

TEST_F(GenerateCli, ProblemOnAGridMapIsSolvedByCbs) {
  ASSERT_EQ(
      run("generate map --kind random --width 16 --height 16 --obstacles 10 --seed 1 --out '" +
          path("r.map") + "'"),
      0)
      << err();
  // A lattice and a PRM (with a seed CBS solves at once; some take it much longer).
  for (const std::string roadmap :
       {"--roadmap lattice --spacing 0.5 --seed 2", "--vertices 150 --seed 3"}) {
    SCOPED_TRACE(roadmap);
    ASSERT_EQ(
        run("generate problem --workspace '" + path("r.map") + "' --robots square,disc --count 6 " +
            roadmap + " --out '" + path("r.yaml") + "'"),
        0)
        << err();
    EXPECT_NE(slurp(path("r.yaml")).find("  map: \"r.map\"\n"), std::string::npos)
        << slurp(path("r.yaml"));
    ASSERT_EQ(run("solve --problem '" + path("r.yaml") + "' -s cbs -t 60 --json"), 0)
        << err() << out();
    expectSolvedAndValid(out());
  }
}

TEST_F(GenerateCli, ProblemBadInputIsOneLineAndExitCodeTwo) {
  const std::string mesh = "generate problem --workspace " + sourceFile("envs/data/warehouse.obj");
  const std::string out_file = " --out '" + path("p.yaml") + "'";
  const std::pair<std::string, std::string> cases[] = {
      {mesh + " --robots disc --count 2", "needs bounds"},
      {mesh + " --bounds 0,0,10 --robots disc --count 2", "--bounds"},
      {mesh + " --bounds 0,0,10,x --robots disc --count 2", "--bounds"},
      {mesh + " --bounds 0,0,10,nan --robots disc --count 2", "--bounds"},
      {mesh + " --bounds 0,0,10,inf --robots disc --count 2", "--bounds"},
      {mesh + " --bounds 0,0,10,1e999 --robots disc --count 2", "--bounds"},
      {mesh + " --bounds 0,0,10,10 --robots disc,blimp --count 2", "'blimp'"},
      {mesh + " --bounds 0,0,10,10 --robots disc --count 2 --roadmap lattice --rotation on",
       "rotation must be off"},
      {mesh + " --bounds 0,0,10,10 --robots disc --count 0", "--count"},
      {mesh + " --bounds 0,0,10,10 --robots disc --count 2 --roadmap rrt", "--roadmap"},
      {mesh + " --bounds 0,0,2,2 --robots disc --count 100 --vertices 400", "too crowded: placed "},
      {"generate problem --workspace " + sourceFile("tests/data/open-4x4.map") +
           " --bounds 0,0,4,4 --robots disc --count 2",
       "bounds come from the map"},
  };
  for (const auto& [args, needle] : cases) {
    SCOPED_TRACE(args);
    EXPECT_EQ(run(args + out_file), 2);
    const std::string message = err();
    EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1) << message;
    EXPECT_NE(message.find(needle), std::string::npos) << message;
  }
  EXPECT_FALSE(fs::exists(path("p.yaml")));
  // The crowded workspace says how many robots fit.
  EXPECT_EQ(run(mesh + " --bounds 0,0,2,2 --robots disc --count 100 --vertices 400" + out_file), 2);
  EXPECT_NE(err().find(" of 100 robots (robot disc-"), std::string::npos) << err();
}

TEST_F(GenerateCli, HelpForEverySubcommand) {
  EXPECT_EQ(run("generate --help"), 0);
  EXPECT_NE(out().find("scen"), std::string::npos);
  EXPECT_NE(out().find("problem"), std::string::npos);
  EXPECT_EQ(run("generate problem --help"), 0);
  EXPECT_NE(out().find("--robots"), std::string::npos);
  EXPECT_EQ(run("generate map --help"), 0);
  EXPECT_NE(out().find("--corridor-width"), std::string::npos);
  EXPECT_EQ(run("generate scen --help"), 0);
  EXPECT_NE(out().find("--agents"), std::string::npos);
}

}  // namespace
}  // namespace mrmp
