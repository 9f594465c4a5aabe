// Runs the built `mrmp render` and `solve --render`: the files written, the conflicts printed,
// and one-line errors (exit code 2) for input that does not fit.

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>

#include "cli_fixture.hpp"

namespace mrmp {
namespace {

using RenderCli = testing::CliTest;

std::string data(const std::string& name) {
  return "'" + (testing::dataDir() / name).string() + "'";
}

void expectOneLineError(const std::string& err, const std::string& needle) {
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find(needle), std::string::npos) << err;
}

// The corridor instance (two agents swapping ends of corridor-1x6, r = 1).
const std::string kCorridor =
    "-m " + data("corridor-1x6.map") + " -a " + data("swap.scen") + " -k 2";

// Writes a plan for the corridor: each agent's vertices at times 0, 1, 2...
void writePlan(const std::string& file, const std::vector<std::vector<int>>& vertices) {
  nlohmann::json agents = nlohmann::json::array();
  for (std::size_t a = 0; a < vertices.size(); ++a) {
    nlohmann::json steps = nlohmann::json::array();
    for (std::size_t t = 0; t < vertices[a].size(); ++t) {
      steps.push_back({{"t", t}, {"v", vertices[a][t]}});
    }
    agents.push_back({{"id", a}, {"steps", steps}});
  }
  std::ofstream(file) << nlohmann::json{{"agents", agents}}.dump();
}

TEST_F(RenderCli, ShowsTheCollisionOfAHandEditedPlan) {
  writePlan(path("plan.json"), {{0, 1, 2, 3, 4, 5}, {5, 4, 3, 2, 1, 0}});
  ASSERT_EQ(run("render " + kCorridor + " --plan '" + path("plan.json") + "' --out '" +
                path("a.html") + "' --svg '" + path("a.svg") + "' --time 2.5"),
            0)
      << err();
  EXPECT_NE(out().find("2 agents, 5 timesteps, 1 conflict\n"), std::string::npos) << out();
  EXPECT_NE(out().find("conflict: agent 0 and agent 1 collide between times 2 and 3 at (3, 0.5)"),
            std::string::npos)
      << out();
  const std::string page = slurp(path("a.html"));
  EXPECT_NE(page.find("window.mrmp"), std::string::npos);
  EXPECT_NE(page.find("[0,1,2,3,3,0.5,1]"), std::string::npos);  // the conflict, as data
  EXPECT_NE(slurp(path("a.svg")).find("class=\"conflict\""), std::string::npos);
  EXPECT_TRUE(err().empty()) << err();
}

TEST_F(RenderCli, SolveRendersThePlanInOneGo) {
  ASSERT_EQ(run("solve -m " + data("open-4x4.map") + " -a " + data("open-4x4.scen") +
                " -k 4 -r 2 -t 30 --json -o '" + path("plan.json") + "' --render '" +
                path("plan.html") + "'"),
            0)
      << err();
  EXPECT_TRUE(nlohmann::json::parse(out())["solved"].get<bool>());  // stdout stays one JSON
  const std::string page = slurp(path("plan.html"));
  EXPECT_NE(page.find("no conflicts"), std::string::npos);
  // render reads the same plan back and writes the same page.
  ASSERT_EQ(run("render -m " + data("open-4x4.map") + " -a " + data("open-4x4.scen") +
                " -k 4 -r 2 --plan '" + path("plan.json") + "' --out '" + path("again.html") + "'"),
            0)
      << err();
  EXPECT_EQ(slurp(path("again.html")), page);
}

TEST_F(RenderCli, DrawsARoadmapWithoutAPlan) {
  ASSERT_EQ(run("render -m " + data("open-4x4.map") + " -r 4 --roadmap-only --svg '" +
                path("r4.svg") + "'"),
            0)
      << err();
  EXPECT_NE(out().find("1 roadmap, "), std::string::npos) << out();
  const std::string svg = slurp(path("r4.svg"));
  EXPECT_NE(svg.find("id=\"roadmaps\""), std::string::npos);
  EXPECT_EQ(svg.find("class=\"agent\""), std::string::npos);
}

TEST_F(RenderCli, DrawsTheRoadmapsOfAProblemFile) {
  const std::string problem =
      "'" + (std::filesystem::path(MRMP_SOURCE_DIR) / "examples/problems/warehouse.yaml").string() +
      "'";
  ASSERT_EQ(run("render --problem " + problem + " --roadmap-only --svg '" + path("w.svg") + "'"), 0)
      << err();
  EXPECT_NE(out().find("3 roadmaps, "), std::string::npos) << out();
  const std::string svg = slurp(path("w.svg"));
  EXPECT_NE(svg.find("<title>car: "), std::string::npos);
  EXPECT_NE(svg.find("id=\"obstacles\" class=\"obstacles\"><path d=\"M"), std::string::npos);
  EXPECT_EQ(
      run("render --problem " + problem + " -r 2 --roadmap-only --svg '" + path("w.svg") + "'"), 2);
  expectOneLineError(err(), "--resolution does not apply to --problem");
}

TEST_F(RenderCli, PlansThatDoNotFitAreOneLineErrors) {
  const std::string plan = path("plan.json");
  const std::string render =
      "render " + kCorridor + " --plan '" + plan + "' --out '" + path("x.html") + "'";
  writePlan(plan, {{0, 1, 2, 3, 4, 5}});
  EXPECT_EQ(run(render), 2);
  expectOneLineError(err(), "plan.json: plan has 1 agents, the instance 2");
  writePlan(plan, {{0, 1, 3, 4, 5}, {5, 4, 3, 2, 1, 0}});
  EXPECT_EQ(run(render), 2);
  expectOneLineError(err(),
                     "plan.json: agent 0 at time 1: moves from vertex 1 to vertex 3, "
                     "which is not an edge of its roadmap");
  writePlan(plan, {{1, 2, 3, 4, 5}, {5, 4, 3, 2, 1, 0}});
  EXPECT_EQ(run(render), 2);
  expectOneLineError(err(), "plan.json: agent 0 starts at vertex 1, not at its start (vertex 0)");
  writePlan(plan, {{0, 1, 2, 3, 4, 5}, {5, 4, 3, 2, 1}});
  EXPECT_EQ(run(render), 2);
  expectOneLineError(err(), "plan.json: agent 1 ends at vertex 1, not at its goal (vertex 0)");
  EXPECT_FALSE(std::filesystem::exists(path("x.html")));
}

TEST_F(RenderCli, BadOptionsAreOneLineErrors) {
  writePlan(path("plan.json"), {{0, 1, 2, 3, 4, 5}, {5, 4, 3, 2, 1, 0}});
  const std::string plan = " --plan '" + path("plan.json") + "'";
  EXPECT_EQ(run("render " + kCorridor + plan), 2);
  expectOneLineError(err(), "give --out FILE.html (animation) and/or --svg FILE.svg");
  EXPECT_EQ(run("render " + kCorridor + " --out '" + path("x.html") + "'"), 2);
  expectOneLineError(err(), "--plan is required (or --roadmap-only)");
  EXPECT_EQ(run("render " + kCorridor + plan + " --svg '" + path("x.svg") + "' --time 6"), 2);
  expectOneLineError(err(), "--time 6 is beyond the plan's last timestep 5 (give 0 to 5)");
  EXPECT_EQ(run("render " + kCorridor + plan + " --out '" + path("x.html") + "' --time 1"), 2);
  expectOneLineError(err(), "--time applies to --svg");
  EXPECT_EQ(run("render " + kCorridor + plan + " --svg '" + path("x.svg") + "' --time -1"), 2);
  expectOneLineError(err(), "--time");
  EXPECT_EQ(run("render " + kCorridor + " --plan '" + path("missing.json") + "' --out '" +
                path("x.html") + "'"),
            2);
  expectOneLineError(err(), "missing.json");
  EXPECT_EQ(run("render " + kCorridor + plan + " --out '" + path("no/such/dir/x.html") + "'"), 2);
  expectOneLineError(err(), "x.html: cannot write the animation");
  EXPECT_EQ(run("render " + kCorridor + plan + " --roadmap-only --svg '" + path("x.svg") + "'"), 2);
  expectOneLineError(err(), "--plan does not apply to --roadmap-only");
  EXPECT_EQ(run("render " + kCorridor + " --roadmap-only --svg '" + path("x.svg") + "'"), 2);
  expectOneLineError(err(), "--scen and --agents do not apply to --roadmap-only");
  EXPECT_EQ(run("render --roadmap-only --svg '" + path("x.svg") + "'"), 2);
  expectOneLineError(err(), "give --map FILE (or --problem FILE) to draw a roadmap");
  EXPECT_EQ(run("render -m " + data("open-4x4.map") + " -r 4096 --roadmap-only --svg '" +
                path("x.svg") + "'"),
            2);
  expectOneLineError(err(), "(--max-vertices)");
}

}  // namespace
}  // namespace mrmp
