// Hostile input to the built CLI: plan files with vertex ids or times that are out of range,
// fractional or of the wrong type; every numeric option out of its range; scenarios naming
// another map. Each must give exit code 2 and one short line naming what is wrong, never a
// valid-looking answer.

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli_fixture.hpp"

namespace mrmp {
namespace {

using nlohmann::json;

std::string data(const std::string& name) {
  return "'" + (testing::dataDir() / name).string() + "'";
}

/// The CLI fixture with a check for one-line errors.
class HostileCli : public testing::CliTest {
 protected:
  /// Exactly one line on stderr holding every one of `needles`, at most 120 characters besides
  /// the paths of the test's folder and of the source tree.
  void expectOneShortLine(const std::vector<std::string>& needles) const {
    const std::string e = err();
    EXPECT_EQ(std::count(e.begin(), e.end(), '\n'), 1) << e;
    std::string rest = e;
    for (const std::string& dir : {dir_.string(), std::string(MRMP_SOURCE_DIR)}) {
      for (std::size_t at = rest.find(dir); at != std::string::npos; at = rest.find(dir)) {
        rest.erase(at, dir.size());
      }
    }
    EXPECT_LE(rest.size(), 120u) << e;
    for (const std::string& n : needles) EXPECT_NE(e.find(n), std::string::npos) << n << ": " << e;
  }
};

class HostilePlan : public HostileCli {
 protected:
  void SetUp() override {
    HostileCli::SetUp();
    ASSERT_EQ(run("solve -m " + data("open-4x4.map") + " -a " + data("open-4x4.scen") +
                  " -k 4 -t 10 -o '" + path("plan.json") + "'"),
              0)
        << err();
    plan_ = json::parse(slurp(path("plan.json")));
    ASSERT_GE(plan_["agents"][1]["steps"].size(), 3u);
  }

  /// Validates `plan` (written to bad.json); the exit code.
  int validate(const json& plan) {
    std::ofstream(path("bad.json")) << plan.dump();
    return run("validate -m " + data("open-4x4.map") + " -a " + data("open-4x4.scen") +
               " -k 4 --plan '" + path("bad.json") + "'");
  }

  /// `plan_` with agent 1's step `step` key `key` set to `value`.
  json withStep(std::size_t step, const std::string& key, const json& value) const {
    json p = plan_;
    p["agents"][1]["steps"][step][key] = value;
    return p;
  }

  json plan_;
};

TEST_F(HostilePlan, TheUnchangedPlanIsValid) { EXPECT_EQ(validate(plan_), 0) << out() << err(); }

TEST_F(HostilePlan, VertexIdsOutsideTheRoadmapAreBadInput) {
  // 2^32 + v was read as v (mod 2^32): the plan looked valid.
  const std::uint64_t v = plan_["agents"][1]["steps"][0]["v"].get<std::uint64_t>();
  EXPECT_EQ(validate(withStep(0, "v", (std::uint64_t(1) << 32) + v)), 2) << out();
  expectOneShortLine({"bad.json", "agent 1", "step 0", std::to_string((1ull << 32) + v),
                      "not one of the roadmap's 16 vertices"});
  EXPECT_EQ(validate(withStep(1, "v", 16)), 2) << out();
  expectOneShortLine({"bad.json", "agent 1", "step 1", "vertex 16"});
  EXPECT_EQ(validate(withStep(1, "v", -2)), 2) << out();
  expectOneShortLine({"bad.json", "agent 1", "step 1", "vertex -2"});
  // -1 marks a step inside an edge: never the start or the end of a path.
  EXPECT_EQ(validate(withStep(0, "v", -1)), 2) << out();
  expectOneShortLine({"bad.json", "agent 1", "step 0", "vertex -1"});
}

TEST_F(HostilePlan, VertexIdsMustBeJsonIntegers) {
  EXPECT_EQ(validate(withStep(1, "v", 3.5)), 2) << out();
  expectOneShortLine({"bad.json", "agent 1", "step 1", "vertex 3.5 is not an integer"});
  EXPECT_EQ(validate(withStep(1, "v", "3")), 2) << out();
  expectOneShortLine({"bad.json", "agent 1", "step 1", "is not an integer"});
  EXPECT_EQ(validate(withStep(1, "v", 1e30)), 2) << out();
  expectOneShortLine({"bad.json", "agent 1", "step 1", "is not an integer"});
}

TEST_F(HostilePlan, TimesMustBeIncreasingNonNegativeIntegers) {
  EXPECT_EQ(validate(withStep(1, "t", -1)), 2) << out();
  expectOneShortLine({"bad.json", "agent 1", "step 1", "time -1"});
  // A negative time on a step inside an edge was skipped unchecked.
  json in_edge = withStep(1, "t", -1);
  in_edge["agents"][1]["steps"][1]["v"] = -1;
  EXPECT_EQ(validate(in_edge), 2) << out();
  expectOneShortLine({"bad.json", "agent 1", "step 1", "time -1"});
  EXPECT_EQ(validate(withStep(1, "t", 1.5)), 2) << out();
  expectOneShortLine({"bad.json", "agent 1", "step 1", "time 1.5 is not an integer"});
  EXPECT_EQ(validate(withStep(2, "t", 1)), 2) << out();
  expectOneShortLine({"bad.json", "agent 1", "step 2", "times must increase"});
  EXPECT_EQ(validate(withStep(0, "t", 1)), 2) << out();
  expectOneShortLine({"bad.json", "agent 1", "step 0", "time 0"});
}

TEST_F(HostilePlan, MissingKeysAndWrongAgentsAreBadInput) {
  json no_v = plan_;
  no_v["agents"][1]["steps"][2].erase("v");
  EXPECT_EQ(validate(no_v), 2) << out();
  expectOneShortLine({"bad.json", "agent 1", "step 2", "no \"v\""});
  json no_steps = plan_;
  no_steps["agents"][3].erase("steps");
  EXPECT_EQ(validate(no_steps), 2) << out();
  expectOneShortLine({"bad.json", "agent 3", "no \"steps\""});
  json empty_steps = plan_;
  empty_steps["agents"][3]["steps"] = json::array();
  EXPECT_EQ(validate(empty_steps), 2) << out();
  expectOneShortLine({"bad.json", "agent 3", "empty"});
  // Agents out of order: each "id" must be its position.
  json swapped = plan_;
  std::swap(swapped["agents"][0], swapped["agents"][1]);
  EXPECT_EQ(validate(swapped), 2) << out();
  expectOneShortLine({"bad.json", "agent 0", "\"id\" is 1"});
  json three = plan_;
  three["agents"].erase(3);
  EXPECT_EQ(validate(three), 2) << out();
  expectOneShortLine({"bad.json", "plan has 3 agents"});
}

using NumberOptions = HostileCli;

TEST_F(NumberOptions, OutOfRangeValuesGiveOneShortLine) {
  const std::string grid = " -m " + data("open-4x4.map") + " -a " + data("open-4x4.scen");
  const std::string solve = "solve" + grid + " -k 2";
  const std::string validate = "validate" + grid + " --plan " + data("open-4x4.map");
  const std::string sweep =
      "experiment '" +
      (std::filesystem::path(MRMP_SOURCE_DIR) / "experiments/presets/quick.yaml").string() + "'";
  const std::string map = "generate map --kind random --out '" + path("m.map") + "'";
  const std::string scen =
      "generate scen --map " + data("open-4x4.map") + " --out '" + path("s.scen") + "'";
  const std::string roadmap = "roadmap -m " + data("open-4x4.map");
  // (arguments, option, message)
  const std::vector<std::vector<std::string>> cases = {
      {solve + " -t -1", "--time-limit", "must be a number of seconds in (0, 1e+07] (got -1)"},
      {solve + " -t 0", "--time-limit", "(got 0)"},
      {solve + " -t nan", "--time-limit", "(got nan)"},
      {solve + " -t inf", "--time-limit", "(got inf)"},
      {solve + " -t 1e9", "--time-limit", "(got 1e9)"},
      {solve + " --node-limit -1", "--node-limit", "must not be negative (got -1)"},
      {solve + " --node-limit 2.5", "--node-limit", "must be a whole number (got 2.5)"},
      {"solve" + grid + " -k 0", "--agents", "must be at least 1 (got 0)"},
      {"solve" + grid + " -k -3", "--agents", "must be at least 1 (got -3)"},
      {"solve" + grid + " -k 2.5", "--agents", "must be a whole number (got 2.5)"},
      {solve + " -r 0", "--resolution", "must be at least 1 (got 0)"},
      {solve + " -r -2", "--resolution", "must be at least 1 (got -2)"},
      {solve + " -r 010", "--resolution", "leading zeros (got 010)"},
      {solve + " --footprint 0", "--footprint", "must be a number in (0, 1] (got 0)"},
      {solve + " --footprint nan", "--footprint", "(got nan)"},
      {solve + " --footprint -0.5", "--footprint", "(got -0.5)"},
      {validate + " -k 0", "--agents", "must be at least 1 (got 0)"},
      {validate + " -k 2 -r 0", "--resolution", "must be at least 1 (got 0)"},
      {validate + " -k 2 --footprint inf", "--footprint", "(got inf)"},
      {sweep + " --jobs 0", "--jobs", "must be at least 1 (got 0)"},
      {sweep + " --jobs -4", "--jobs", "must be at least 1 (got -4)"},
      {map + " --width 1 --height 8", "--width", "must be at least 2 (got 1)"},
      {map + " --width 8 --height 5000", "--height", "must be at most 4096 (got 5000)"},
      {map + " --width 8 --height 8 --obstacles nan", "--obstacles", "in [0, 90] (got nan)"},
      {map + " --width 8 --height 8 --obstacles 95", "--obstacles", "in [0, 90] (got 95)"},
      {map + " --width 8 --height 8 --room-size 0", "--room-size", "at least 1 (got 0)"},
      {map + " --width 8 --height 8 --corridor-width 0", "--corridor-width", "(got 0)"},
      {map + " --width 8 --height 8 --seed -1", "--seed", "must not be negative (got -1)"},
      {scen + " --agents 0", "--agents", "must be at least 1 (got 0)"},
      {scen + " --agents 2 --seed -1", "--seed", "must not be negative (got -1)"},
      {roadmap + " -r 0", "--resolution", "must be at least 1 (got 0)"},
      {roadmap + " --footprint nan", "--footprint", "(got nan)"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c[0]);
    EXPECT_EQ(run(c[0]), 2) << out();
    EXPECT_EQ(err().rfind("mrmp: error: " + c[1] + ": ", 0), 0u) << err();
    expectOneShortLine({c[2]});
  }
}

using ScenarioMapName = HostileCli;

TEST_F(ScenarioMapName, AScenarioForAnotherMapIsBadInput) {
  // open-4x4.scen with its second agent's line naming another map of the same size.
  std::string text = slurp((testing::dataDir() / "open-4x4.scen").string());
  const std::size_t second = text.find("open-4x4.map", text.find("open-4x4.map") + 1);
  ASSERT_NE(second, std::string::npos);
  std::ofstream(path("other.scen")) << text.substr(0, second) + "empty-4-4.map" +
                                           text.substr(second + std::string("open-4x4.map").size());
  const std::string problem =
      " -m " + data("open-4x4.map") + " -a '" + path("other.scen") + "' -k 2";
  for (const std::string& command :
       {"solve" + problem, "validate" + problem + " --plan " + data("open-4x4.map")}) {
    SCOPED_TRACE(command);
    EXPECT_EQ(run(command), 2) << out();
    expectOneShortLine({"other.scen:3:", "'empty-4-4.map'", "'open-4x4'"});
  }
  // One agent uses only line 2, which names the right map.
  EXPECT_EQ(run("solve -m " + data("open-4x4.map") + " -a '" + path("other.scen") + "' -k 1"), 0)
      << err();
  // Only the file name counts, not the folder.
  text.replace(text.find("open-4x4.map"), 12, "maps/open-4x4.map");
  std::ofstream(path("folder.scen")) << text;
  EXPECT_EQ(run("solve -m " + data("open-4x4.map") + " -a '" + path("folder.scen") + "' -k 2"), 0)
      << err();
}

TEST_F(ScenarioMapName, GeneratedScenariosNameTheirMapFile) {
  std::filesystem::create_directories(path("maps"));
  ASSERT_EQ(run("generate map --kind random --width 12 --height 10 --seed 3 --out '" +
                path("maps/r12.map") + "'"),
            0)
      << err();
  ASSERT_EQ(run("generate scen --map '" + path("maps/r12.map") + "' --agents 3 --out '" +
                path("r12.scen") + "'"),
            0)
      << err();
  const std::string scen = slurp(path("r12.scen"));
  EXPECT_NE(scen.find("\tr12.map\t"), std::string::npos) << scen;
  EXPECT_EQ(scen.find("maps/"), std::string::npos) << scen;
  EXPECT_EQ(run("solve -m '" + path("maps/r12.map") + "' -a '" + path("r12.scen") + "' -k 3"), 0)
      << err();
}

}  // namespace
}  // namespace mrmp
