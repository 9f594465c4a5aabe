// Options that do not apply are errors, and builds over the --max-vertices budget fail before
// anything is allocated: `mrmp solve`, `validate` and `roadmap` give one line and exit code 2.

#include <algorithm>
#include <chrono>
#include <fstream>
#include <string>
#include <utility>

#include "cli_fixture.hpp"

namespace mrmp {
namespace {

using OptionRules = testing::CliTest;

std::string data(const std::string& name) {
  return "'" + (testing::dataDir() / name).string() + "'";
}

const std::string kRobots = (std::filesystem::path(MRMP_SOURCE_DIR) / "robots/models").string();
const std::string kWarehouse =
    "'" + (std::filesystem::path(MRMP_SOURCE_DIR) / "examples/problems/warehouse.yaml").string() +
    "'";

// Exactly one line on stderr, containing `needle`.
void expectOneLineError(const std::string& err, const std::string& needle) {
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find(needle), std::string::npos) << err;
}

// Wall time of `f` in seconds.
template <class F>
double seconds(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

TEST_F(OptionRules, MovingAiOptionsWithAProblemFileAreErrors) {
  const std::pair<const char*, const char*> cases[] = {
      {"-r 2", "--resolution does not apply to --problem (the problem file sets its roadmap)"},
      {"--resolution 1", "--resolution does not apply to --problem"},
      {"--footprint 0.3", "--footprint does not apply to --problem"},
      {"-k 2", "--agents does not apply to --problem"},
  };
  for (const auto& [option, message] : cases) {
    SCOPED_TRACE(option);
    EXPECT_EQ(run("solve --problem " + kWarehouse + " " + option), 2) << out();
    expectOneLineError(err(), message);
  }
  EXPECT_EQ(run("solve --problem " + kWarehouse + " -a " + data("open-4x4.scen")), 2);
  expectOneLineError(err(), "--scen does not apply to --problem");
  EXPECT_EQ(run("solve --problem " + kWarehouse + " -m " + data("open-4x4.map")), 2);
  expectOneLineError(err(), "--map does not apply to --problem");
  // validate takes the same options.
  std::ofstream(path("plan.json")) << "{}\n";
  EXPECT_EQ(run("validate --problem " + kWarehouse + " -r 2 --plan '" + path("plan.json") + "'"),
            2);
  expectOneLineError(err(), "--resolution does not apply to --problem");
  EXPECT_EQ(run("validate --problem " + kWarehouse + " --footprint 0.3 --plan '" +
                path("plan.json") + "'"),
            2);
  expectOneLineError(err(), "--footprint does not apply to --problem");
}

TEST_F(OptionRules, ResolutionOverMaxVerticesIsAnErrorBeforeBuilding) {
  ASSERT_EQ(run("generate map --kind random --width 16 --height 16 --obstacles 0 --seed 1 --out '" +
                path("open.map") + "'"),
            0)
      << err();
  ASSERT_EQ(run("generate scen --map '" + path("open.map") + "' --agents 2 --seed 1 --out '" +
                path("open.scen") + "'"),
            0)
      << err();
  const std::string instance = " -m '" + path("open.map") + "' -a '" + path("open.scen") + "' -k 2";
  // 256 cells at r = 64: 1,048,576 predicted vertices.
  const std::string message =
      "open.map: resolution 64 gives about 1,048,576 roadmap vertices, over the budget of "
      "100,000 (--max-vertices)";
  EXPECT_EQ(run("solve" + instance + " -r 64 --max-vertices 100000"), 2) << out();
  expectOneLineError(err(), message);
  EXPECT_EQ(
      run("validate" + instance + " -r 64 --max-vertices 100000 --plan '" + path("open.map") + "'"),
      2);
  expectOneLineError(err(), message);
  EXPECT_EQ(run("roadmap -m '" + path("open.map") + "' -r 64 --max-vertices 100000"), 2);
  expectOneLineError(err(), message);
  // Within the budget it builds.
  EXPECT_EQ(run("roadmap -m '" + path("open.map") + "' -r 4 --max-vertices 100000 --json"), 0)
      << err();
  EXPECT_EQ(run("solve" + instance + " -r 0"), 2);
  EXPECT_EQ(run("solve" + instance + " --max-vertices 0"), 2);
  expectOneLineError(err(), "--max-vertices");
}

TEST_F(OptionRules, AbsurdResolutionFailsFastOnTheDefaultBudget) {
  const double s = seconds([&] {
    EXPECT_EQ(run("solve -m " + data("open-4x4.map") + " -a " + data("open-4x4.scen") +
                  " -k 2 -r 100000"),
              2);
  });
  expectOneLineError(err(),
                     "resolution 100000 gives about 160,000,000,000 roadmap vertices, "
                     "over the budget of 20,000,000 (--max-vertices)");
  // Checked before anything is allocated; building it would take minutes or exhaust memory, so
  // the generous bound only catches a missing check, not a slow machine.
  EXPECT_LT(s, 20.0);
  // width * r * height * r overflows 64 bits: it must not wrap around to a small count.
  EXPECT_EQ(run("roadmap -m " + data("open-4x4.map") + " -r 2147483647"), 2);
  expectOneLineError(err(), "resolution 2147483647 gives more than");
}

TEST_F(OptionRules, HugeProblemFileRoadmapsFailFast) {
  const std::string disc = kRobots + "/disc.urdf";
  std::ofstream(path("prm.yaml")) << "workspace: {bounds: [0, 0, 10, 10]}\nrobots:\n"
                                  << "  - {name: a, urdf: " << disc
                                  << ", start: [1, 1, 0], goal: [9, 9, 0]}\n"
                                  << "roadmap:\n  kind: prm\n  vertices: 1000000000\n";
  double s = seconds([&] { EXPECT_EQ(run("solve --problem '" + path("prm.yaml") + "'"), 2); });
  expectOneLineError(err(),
                     "prm.yaml:6: roadmap.vertices 1,000,000,000 is over the budget of "
                     "20,000,000 roadmap vertices (--max-vertices)");
  EXPECT_LT(s, 20.0);
  std::ofstream(path("lattice.yaml"))
      << "workspace: {bounds: [0, 0, 10, 10]}\nrotation: false\n"
      << "robots:\n  - {name: a, urdf: " << disc << ", start: [1, 1], goal: [9, 9]}\n"
      << "roadmap:\n  kind: lattice\n  spacing: 1e-9\n";
  s = seconds([&] { EXPECT_EQ(run("solve --problem '" + path("lattice.yaml") + "'"), 2); });
  expectOneLineError(err(), "lattice.yaml:7: roadmap.spacing 1e-9 gives more than");
  EXPECT_NE(err().find("lattice points, over the budget of 20,000,000 (--max-vertices)"),
            std::string::npos)
      << err();
  EXPECT_LT(s, 20.0);
  // --max-vertices applies to problem files too.
  EXPECT_EQ(run("solve --problem " + kWarehouse + " --max-vertices 100"), 2);
  expectOneLineError(err(), "warehouse.yaml");
  EXPECT_NE(err().find("roadmap.vertices 120 for 3 robot types (one roadmap each) is 360 "
                       "roadmap vertices, over the budget of 100 (--max-vertices)"),
            std::string::npos)
      << err();
}

}  // namespace
}  // namespace mrmp
