// Runs the built `mrmp recommend` (advice, --learn, --evaluate), `solve --solver auto` and a
// sweep with `solvers: [auto]`: the choices, the recorded solver, and one-line errors for bad
// input.

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <string>

#include "cli_fixture.hpp"

namespace mrmp {
namespace {

using nlohmann::json;

class RecommendCli : public testing::CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    // Four small maps of the four classes (checked below), in maps/.
    std::filesystem::create_directories(path("maps"));
    const std::string gen = "generate map --out '" + path("maps/");
    ASSERT_EQ(run(gen + "empty.map' --kind empty --width 12 --height 12"), 0) << err();
    ASSERT_EQ(run(gen + "random.map' --kind random --width 16 --height 16 --obstacles 10 "
                        "--seed 2"),
              0)
        << err();
    ASSERT_EQ(run(gen + "maze.map' --kind maze --width 32 --height 32 --seed 1"), 0) << err();
    ASSERT_EQ(run(gen + "room.map' --kind room --width 32 --height 32 --seed 1"), 0) << err();
  }

  std::string map(const std::string& name) const {
    return "'" + path("maps/" + name + ".map") + "'";
  }

  json recommend(const std::string& args) {
    EXPECT_EQ(run("recommend --json " + args), 0) << err();
    return json::parse(out());
  }

  void write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name), std::ios::binary) << text;
  }

  /// A results file in the study's format: on every map, 4 agents solved by both (CBS faster),
  /// 8 agents by CBSw/P only.
  void writeStudyResults(const std::string& name) const {
    std::string csv =
        "map_name,resolution,scenario,algorithm,agents,time,cost,evaluated_nodes,total_nodes\n";
    for (const char* m : {"empty", "random", "maze", "room"}) {
      csv += std::string(m) + ",1,1,CBS,4,0.1,20,1,1\n";
      csv += std::string(m) + ",1,1,PBS,4,0.2,20,1,1\n";
      csv += std::string(m) + ",1,1,PBS,8,0.5,44,3,5\n";
    }
    write(name, csv);
  }
};

// Exactly one line on stderr, naming `needle`.
void expectOneLineError(const std::string& err, const std::string& needle) {
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find(needle), std::string::npos) << err;
}

TEST_F(RecommendCli, WalksTheFlowchartWithTheNumbers) {
  const json open = recommend("--map " + map("empty") + " -k 4");
  EXPECT_EQ(open["topology"]["class"], "open");
  EXPECT_EQ(open["choice"], "cbswp");
  EXPECT_EQ(open["advice"]["policy"], "flowchart");
  EXPECT_EQ(open["advice"]["path"].size(), 1u);
  EXPECT_EQ(recommend("--map " + map("random") + " -k 4")["choice"], "cbswp");
  for (const char* narrow : {"maze", "room"}) {
    SCOPED_TRACE(narrow);
    // Few agents at r = 1: the preference decides (complete by default).
    const json few = recommend("--map " + map(narrow) + " -k 4");
    EXPECT_EQ(few["topology"]["class"], "narrow");
    EXPECT_EQ(few["choice"], "cbs");
    ASSERT_EQ(few["advice"]["path"].size(), 5u);
    EXPECT_EQ(few["advice"]["path"][2]["question"], "many agents for the free space?");
    EXPECT_FALSE(few["advice"]["path"][2]["answer"].get<bool>());
    EXPECT_EQ(recommend("--map " + map(narrow) + " -k 4 --prefer fast")["choice"], "cbswp");
    // A finer roadmap, or agents on more than 10 % of the free cells: aggressive.
    EXPECT_EQ(recommend("--map " + map(narrow) + " -k 4 -r 2")["choice"], "cbswp");
    const json many = recommend("--map " + map(narrow) + " -k 90");
    EXPECT_EQ(many["choice"], "cbswp");
    EXPECT_GT(many["agent_density"].get<double>(), 0.1);
    EXPECT_TRUE(many["advice"]["path"][2]["answer"].get<bool>());
  }
  // The text form prints the path.
  ASSERT_EQ(run("recommend --map " + map("maze") + " -k 4"), 0) << err();
  EXPECT_NE(out().find("advice     CBS (flowchart; solve -s cbs)"), std::string::npos) << out();
  EXPECT_NE(out().find("speed preferred over completeness? (prefer complete): no"),
            std::string::npos)
      << out();
}

TEST_F(RecommendCli, ProblemFilesUseTheirFirstRobotTypesRoadmap) {
  const std::string problem =
      "'" +
      (testing::dataDir().parent_path().parent_path() / "examples/problems/warehouse.yaml")
          .string() +
      "'";
  const json j = recommend("--problem " + problem);
  EXPECT_EQ(j["agents"], 4);
  EXPECT_TRUE(j["choice"] == "cbs" || j["choice"] == "cbswp");
  EXPECT_GT(j["topology"]["vertices"].get<int>(), 0);
  EXPECT_GT(j["free_area"].get<double>(), 0.0);
  EXPECT_EQ(run("recommend --problem " + problem + " -k 3"), 2);
  expectOneLineError(err(), "--agents does not apply to --problem");
}

TEST_F(RecommendCli, BadInputIsOneLineAndExitCode2) {
  const std::pair<std::string, std::string> cases[] = {
      {"recommend", "give --map FILE --agents K"},
      {"recommend --map " + map("maze"), "--map needs --agents K"},
      {"recommend --map " + map("maze") + " -k 0", "--agents"},
      {"recommend --map " + map("maze") + " -k 4 --prefer quick", "--prefer"},
      {"recommend --map " + map("maze") + " -k 4 --max-depth 2", "--max-depth applies to"},
      {"recommend --map " + map("maze") + " -k 4 --model-out m.txt", "--model-out applies to"},
      {"recommend --map " + map("maze") + " -k 4 --slower-loss 0.3", "--slower-loss applies to"},
      {"recommend --learn " + map("maze"), "--learn needs --model-out FILE"},
      {"recommend --learn " + map("maze") + " --evaluate " + map("maze"), "separate runs"},
      {"recommend --map " + map("maze") + " -k 4 --maps '" + path("maps") + "'",
       "--maps applies to --learn and --evaluate only"},
      {"solve -m '" + testing::dataDir().string() + "/open-4x4.map' -a '" +
           testing::dataDir().string() + "/open-4x4.scen' -k 4 -s cbs --prefer fast",
       "--prefer applies to --solver auto only"},
      {"report '" + path("maps/maze.map") + "' -o '" + path("rep") + "' --scenarios 3-1",
       "--scenarios: expected ids and ranges such as 1-25"},
  };
  for (const auto& [args, needle] : cases) {
    SCOPED_TRACE(args);
    EXPECT_EQ(run(args), 2);
    expectOneLineError(err(), needle);
  }
  // A malformed model names its file and line, in recommend and in solve.
  write("bad-model.txt", "mrmp-advice-model 1\nrule agentz <= 3 -> cbs\notherwise cbs\n");
  EXPECT_EQ(run("recommend --map " + map("maze") + " -k 4 --model '" + path("bad-model.txt") + "'"),
            2);
  expectOneLineError(err(), "bad-model.txt:2: unknown feature 'agentz'");
  const std::string data = testing::dataDir().string();
  EXPECT_EQ(run("solve -m '" + data + "/open-4x4.map' -a '" + data +
                "/open-4x4.scen' -k 4 -s auto --model '" + path("bad-model.txt") + "'"),
            2);
  expectOneLineError(err(), "bad-model.txt:2: unknown feature 'agentz'");
  // Results without any map found, and a malformed results file.
  writeStudyResults("results.csv");
  EXPECT_EQ(run("recommend --evaluate '" + path("results.csv") + "'"), 2);
  expectOneLineError(err(), "on a map found (give --maps DIR)");
  write("broken.csv",
        "map_name,resolution,scenario,algorithm,agents,time,cost,evaluated_nodes,"
        "total_nodes\nmaze,1,1,CBS,four,0.1,20,1,1\n");
  EXPECT_EQ(run("recommend --evaluate '" + path("broken.csv") + "' --maps '" + path("maps") + "'"),
            2);
  expectOneLineError(err(), "broken.csv:2: ");
}

TEST_F(RecommendCli, LearnsAModelAndEvaluatesEveryPolicy) {
  writeStudyResults("results.csv");
  const std::string maps = " --maps '" + path("maps") + "'";
  const json ev = recommend("--evaluate '" + path("results.csv") + "'" + maps);
  EXPECT_EQ(ev["cases"], 8);
  EXPECT_EQ(ev["maps"], 4);
  EXPECT_EQ(ev["learned_policy"], "leave-one-map-out");
  EXPECT_DOUBLE_EQ(ev["hit_rate_always_cbs"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(ev["faster_rate_always_cbs"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(ev["hit_rate_always_cbswp"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(ev["faster_rate_always_cbswp"].get<double>(), 0.5);
  // Open and random maps -> CBSw/P; the narrow maze and room at r = 1 with few agents -> CBS.
  EXPECT_DOUBLE_EQ(ev["hit_rate_flowchart"].get<double>(), 0.75);
  EXPECT_DOUBLE_EQ(ev["faster_rate_flowchart"].get<double>(), 0.5);
  // Fitted on three maps each, too few for a split: CBSw/P, which never fails here.
  EXPECT_DOUBLE_EQ(ev["hit_rate_learned"].get<double>(), 1.0);
  EXPECT_EQ(ev["policies"]["flowchart"]["solved"], 6);
  EXPECT_EQ(ev["per_map"]["maze"]["flowchart"]["cases"], 2);

  ASSERT_EQ(run("recommend --learn '" + path("results.csv") + "'" + maps + " --model-out '" +
                path("model.txt") + "'"),
            0)
      << err();
  EXPECT_NE(out().find("fitted on 8 cases of 4 maps"), std::string::npos) << out();
  const std::string model = slurp(path("model.txt"));
  EXPECT_NE(model.find("mrmp-advice-model 1"), std::string::npos) << model;
  EXPECT_NE(model.find("maps empty maze random room"), std::string::npos) << model;
  EXPECT_NE(model.find("otherwise cbswp"), std::string::npos) << model;

  const json with_model = recommend("--evaluate '" + path("results.csv") + "'" + maps +
                                    " --model '" + path("model.txt") + "'");
  EXPECT_EQ(with_model["learned_policy"], "model " + path("model.txt"));
  EXPECT_EQ(with_model["learned_in_sample_cases"], 8);
  const json advice =
      recommend("--map " + map("maze") + " -k 4 --model '" + path("model.txt") + "'");
  EXPECT_EQ(advice["advice"]["policy"], "model");
  EXPECT_EQ(advice["choice"], "cbswp");

  // The report gets an advice section when both solvers and the maps are there.
  ASSERT_EQ(run("report '" + path("results.csv") + "' -o '" + path("rep") + "' --no-pdf" + maps), 0)
      << err();
  const std::string index = slurp(path("rep/index.html"));
  EXPECT_NE(index.find("<h2>Solver advice</h2>"), std::string::npos);
  EXPECT_NE(index.find("always CBSw/P</td><td>100.0 %"), std::string::npos) << index;
  ASSERT_EQ(run("report '" + path("results.csv") + "' -o '" + path("rep2") + "' --no-pdf"), 0);
  EXPECT_EQ(slurp(path("rep2/index.html")).find("Solver advice"), std::string::npos);
}

TEST_F(RecommendCli, SolveAutoRecordsTheSolverThatRan) {
  const std::string data = testing::dataDir().string();
  const std::string open = "solve -m '" + data + "/open-4x4.map' -a '" + data +
                           "/open-4x4.scen' -k 4 -t 10 --json -s auto";
  ASSERT_EQ(run(open), 0) << err();
  json j = json::parse(out());
  EXPECT_EQ(j["solver"], "cbswp");
  EXPECT_EQ(j["auto_choice"], "cbswp");
  EXPECT_EQ(j["advice"]["policy"], "flowchart");
  EXPECT_TRUE(j["valid"].get<bool>());
  // A model that always says CBS.
  write("cbs.txt", "mrmp-advice-model 1\notherwise cbs\n");
  ASSERT_EQ(run(open + " --model '" + path("cbs.txt") + "'"), 0) << err();
  j = json::parse(out());
  EXPECT_EQ(j["solver"], "cbs");
  EXPECT_EQ(j["auto_choice"], "cbs");
  EXPECT_EQ(j["advice"]["policy"], "model");
  // The maze at r = 1 with few agents: CBS, or CBSw/P when speed is preferred.
  ASSERT_EQ(
      run("generate scen --map " + map("maze") + " --agents 4 --out '" + path("maze.scen") + "'"),
      0);
  const std::string maze =
      "solve -m " + map("maze") + " -a '" + path("maze.scen") + "' -k 4 -t 30 --json -s auto";
  ASSERT_EQ(run(maze), 0) << err();
  EXPECT_EQ(json::parse(out())["solver"], "cbs");
  ASSERT_EQ(run(maze + " --prefer fast"), 0) << err();
  EXPECT_EQ(json::parse(out())["solver"], "cbswp");
}

TEST_F(RecommendCli, SweepsRunAutoAndRecordTheChoice) {
  ASSERT_EQ(run("generate scen --map " + map("maze") + " --agents 8 --out '" +
                path("maps/maze-random-1.scen") + "'"),
            0);
  ASSERT_EQ(run("generate scen --map " + map("empty") + " --agents 8 --out '" +
                path("maps/empty-random-1.scen") + "'"),
            0);
  write("sweep.yaml",
        "name: auto\nmaps: [maps/empty.map, maps/maze.map]\n"
        "scenarios: {dir: maps, ids: [1]}\nresolutions: [1]\n"
        "solvers: [auto, {name: auto, params: {prefer: fast}}]\n"
        "agents: [2, 4]\ntime_limit: 10\n");
  ASSERT_EQ(run("experiment '" + path("sweep.yaml") + "' --jobs 2 --out '" + path("out") + "'"), 0)
      << err();
  // Every row is algorithm auto; its params name the choice: CBSw/P on the open map, CBS on
  // the maze with few agents unless speed is preferred.
  std::ifstream in(path("out/results.csv"));
  std::string line;
  std::getline(in, line);
  int rows = 0;
  while (std::getline(in, line)) {
    ++rows;
    EXPECT_NE(line.find(",1,1,auto,"), std::string::npos) << line;
    const bool maze = line.rfind("maze,", 0) == 0;
    const bool fast = line.find(",prefer=fast;chosen=") != std::string::npos;
    EXPECT_TRUE(fast || line.find(",prefer=complete;chosen=") != std::string::npos) << line;
    EXPECT_NE(line.find(maze && !fast ? "chosen=cbs," : "chosen=cbswp,"), std::string::npos)
        << line;
  }
  EXPECT_EQ(rows, 8);
  // A rerun finds every instance done, although the rows' params also name the choice.
  ASSERT_EQ(run("experiment '" + path("sweep.yaml") + "' --jobs 2 --out '" + path("out") + "'"), 0)
      << err();
  EXPECT_NE(out().find("0 instances run"), std::string::npos) << out();
  EXPECT_NE(out().find("8 already in the results"), std::string::npos) << out();

  // The report labels the policy, not the solvers it chose.
  ASSERT_EQ(run("report '" + path("out/results.csv") + "' -o '" + path("rep") + "' --no-pdf"), 0)
      << err();
  const std::string summary = slurp(path("rep/summary.csv"));
  EXPECT_NE(summary.find(",auto[prefer=complete],"), std::string::npos) << summary;
  EXPECT_NE(summary.find(",auto[prefer=fast],"), std::string::npos) << summary;
  EXPECT_EQ(summary.find("chosen"), std::string::npos) << summary;

  // Bad auto parameters name the sweep file, line and key; a bad model its own file and line.
  write("bad.yaml",
        "name: bad\nmaps: [maps/maze.map]\nscenarios: {dir: maps, ids: [1]}\n"
        "resolutions: [1]\nsolvers:\n  - {name: auto, params: {prefer: quick}}\n"
        "agents: [4]\ntime_limit: 5\n");
  EXPECT_EQ(run("experiment '" + path("bad.yaml") + "' --dry-run"), 2);
  expectOneLineError(err(),
                     "bad.yaml:6: solvers[0].params.prefer: preference must be complete "
                     "or fast, got 'quick'");
  write("bad2.yaml",
        "name: bad\nmaps: [maps/maze.map]\nscenarios: {dir: maps, ids: [1]}\n"
        "resolutions: [1]\nsolvers:\n  - {name: auto, params: {seed: 3}}\n"
        "agents: [4]\ntime_limit: 5\n");
  EXPECT_EQ(run("experiment '" + path("bad2.yaml") + "' --dry-run"), 2);
  expectOneLineError(err(), "unknown parameter of auto (known: prefer, model)");
  write("model.txt", "mrmp-advice-model 1\nrule resolution >> 1 -> cbs\notherwise cbs\n");
  write("bad3.yaml",
        "name: bad\nmaps: [maps/maze.map]\nscenarios: {dir: maps, ids: [1]}\n"
        "resolutions: [1]\nsolvers:\n  - {name: auto, params: {model: model.txt}}\n"
        "agents: [4]\ntime_limit: 5\n");
  EXPECT_EQ(run("experiment '" + path("bad3.yaml") + "' --dry-run"), 2);
  expectOneLineError(err(), "model.txt:2: expected <= or > after resolution");
}

}  // namespace
}  // namespace mrmp
