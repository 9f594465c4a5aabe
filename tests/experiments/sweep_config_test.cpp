#include "mrmp/experiments/sweep_config.hpp"

#include <gtest/gtest.h>

#include <map>
#include <string>

#include "experiment_fixture.hpp"
#include "mrmp/experiments/series_schedule.hpp"
#include "mrmp/error.hpp"

namespace mrmp {
namespace {

namespace fs = std::filesystem;
using testing::ScratchDir;

class SweepConfigTest : public ::testing::Test {
 protected:
  void SetUp() override {
    MapGenParams p;
    p.width = 6;
    p.height = 6;
    testing::writeMap(dir_.path(), "a-6-6", p, 2, 4);
    p.kind = MapKind::Random;
    testing::writeMap(dir_.path(), "b-6-6", p, 2, 4);
  }

  SweepConfig parse(const std::string& yaml, const std::map<std::string, std::string>& vars = {}) {
    return parseSweepConfig(yaml, "sweep.yaml", dir_.path().string(),
                            [vars](const std::string& n) -> std::optional<std::string> {
                              const auto it = vars.find(n);
                              if (it == vars.end()) return std::nullopt;
                              return it->second;
                            });
  }

  /// The message of the error parsing `yaml` raises (fails the test when none).
  std::string error(const std::string& yaml) {
    try {
      parse(yaml);
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no error for:\n" << yaml;
    return {};
  }

  /// A valid sweep with line `key: value` replaced (or added).
  static std::string with(const std::string& key, const std::string& value) {
    std::map<std::string, std::string> lines = {
        {"maps", "[a-6-6.map, b-6-6.map]"},
        {"scenarios", "{dir: ., ids: [2, 1]}"},
        {"resolutions", "[2, 1]"},
        {"solvers", "[cbs, {name: cbswp}, {name: pp, params: {restarts: 3}}]"},
        {"agents", "{start: 2, step: 2, max: 4}"},
        {"time_limit", "1.5"}};
    if (value.empty()) {
      lines.erase(key);
    } else {
      lines[key] = value;
    }
    std::string out;
    for (const auto& [k, v] : lines) out += k + ": " + v + "\n";
    return out;
  }

  ScratchDir dir_{"config"};
};

TEST_F(SweepConfigTest, ParsesAValidSweep) {
  const SweepConfig c = parse(with("name", "demo") + "memory_limit_mb: 512\nseeds: [3, 1]\n" +
                              "edge_check: swept\nfootprint: 0.4\n");
  EXPECT_EQ(c.name, "demo");
  ASSERT_EQ(c.maps.size(), 2u);
  EXPECT_EQ(fs::path(c.maps[0]).filename(), "a-6-6.map");
  EXPECT_TRUE(fs::path(c.maps[0]).is_absolute());
  EXPECT_EQ(c.scenario_ids, (std::vector<int>{1, 2}));
  EXPECT_EQ(c.resolutions, (std::vector<int>{1, 2}));
  ASSERT_EQ(c.solvers.size(), 3u);
  EXPECT_FALSE(c.solvers[0].takes_seed);
  EXPECT_TRUE(c.solvers[2].takes_seed);
  EXPECT_EQ(c.solvers[2].params, (ParamList{{"restarts", "3"}}));
  EXPECT_TRUE(c.agents.until_failure);
  EXPECT_EQ(c.agents.start, 2);
  EXPECT_EQ(c.agents.max, 4);
  EXPECT_DOUBLE_EQ(c.time_limit_s, 1.5);
  EXPECT_EQ(c.memory_limit_mb, 512u);
  EXPECT_EQ(c.seeds, (std::vector<std::uint64_t>{3, 1}));
  EXPECT_EQ(c.edge_check, EdgeCheck::Swept);
  EXPECT_DOUBLE_EQ(c.footprint, 0.4);
  EXPECT_EQ(fs::path(c.scenarioFile("a-6-6", 2)).filename(), "a-6-6-random-2.scen");

  // Seeds reach the solvers that take one; every series records its full parameter list.
  const std::vector<Series> series = planSeries(c);
  EXPECT_EQ(series.size(), 2u * 2u * 2u * 3u * 2u);
  for (const Series& s : series) {
    const bool has_seed = s.params_text.find("seed=" + std::to_string(s.seed)) != std::string::npos;
    EXPECT_EQ(has_seed, s.solver == "pp") << s.params_text;
  }
}

TEST_F(SweepConfigTest, DefaultsAndExplicitAgentList) {
  const SweepConfig c = parse(with("agents", "[8, 4, 12]"));
  EXPECT_EQ(c.name, "sweep");
  EXPECT_FALSE(c.agents.until_failure);
  EXPECT_EQ(c.agents.counts, (std::vector<int>{8, 4, 12}));
  EXPECT_EQ(c.memory_limit_mb, 4096u);
  EXPECT_EQ(c.seeds, (std::vector<std::uint64_t>{1}));
  EXPECT_EQ(c.edge_check, EdgeCheck::Midpoint);
}

TEST_F(SweepConfigTest, MapFoldersAndVariables) {
  const SweepConfig c = parse(with("maps", "[\"${DATA}\"]") + "", {{"DATA", dir_.path().string()}});
  EXPECT_EQ(c.maps.size(), 2u);
  EXPECT_EQ(c.variables, (std::set<std::string>{"DATA"}));
  const SweepConfig d = parse(with("maps", "[\"${NOPE:-.}/b-6-6.map\"]"));
  ASSERT_EQ(d.maps.size(), 1u);
  EXPECT_EQ(fs::path(d.maps[0]).filename(), "b-6-6.map");
  EXPECT_NE(error(with("maps", "[\"${NOPE}/b-6-6.map\"]")).find("maps[0]: variable ${NOPE}"),
            std::string::npos);
}

TEST_F(SweepConfigTest, EveryErrorNamesItsKey) {
  const std::pair<std::string, std::string> cases[] = {
      {with("colour", "red"), "colour: unknown key"},
      {with("time_limit", ""), "time_limit: required"},
      {with("maps", ""), "maps: required"},
      {with("maps", "[nowhere.map]"), "maps[0]: no such .map file or directory"},
      {with("maps", "[]"), "maps: expected a non-empty list"},
      {with("maps", "[a-6-6.map, a-6-6-random-1.scen]"), "maps[1]"},
      {with("scenarios", "{dir: ., ids: [1, x]}"), "scenarios.ids: expected an integer"},
      {with("scenarios", "{dir: ., ids: [1, 1]}"), "scenarios.ids: duplicate"},
      {with("scenarios", "{dir: ., ids: [1], kind: random}"), "scenarios.kind: unknown key"},
      {with("scenarios", "{ids: [1]}"), "scenarios.dir: required"},
      {with("scenarios", "{dir: nowhere, ids: [1]}"), "scenarios.dir: no such directory"},
      {with("scenarios", "{dir: ., ids: [3]}"), "scenarios: missing scenario file"},
      {with("resolutions", "[0]"), "resolutions: must be in [1, 64]"},
      {with("resolutions", "[1, 1]"), "resolutions: duplicate"},
      {with("solvers", "[cbs, astar]"), "solvers[1]: unknown solver 'astar'"},
      {with("solvers", "[{name: cbs, params: {bogus: 1}}]"), "solvers[0]"},
      {with("solvers", "[{params: {}}]"), "solvers[0].name: required"},
      {with("solvers", "[{name: cbs, colour: 1}]"), "solvers[0].colour: unknown key"},
      {with("solvers", "[{name: pp, params: {seed: 4}}]"), "solvers[0].params.seed"},
      {with("solvers", "[cbs, cbs]"), "solvers[1]: the same solver"},
      {with("agents", "{start: 0}"), "agents.start: must be in"},
      {with("agents", "{start: 4, stride: 4}"), "agents.stride: unknown key"},
      {with("agents", "{start: 8, max: 4}"), "agents.max: smaller"},
      {with("agents", "many"), "agents: expected {start, step[, max]} or a list"},
      {with("agents", "[4, 4]"), "agents: count 4 listed twice"},
      {with("time_limit", "-1"), "time_limit: must be in"},
      {with("time_limit", "soon"), "time_limit: expected a number"},
      {with("memory_limit_mb", "0"), "memory_limit_mb: must be in"},
      {with("seeds", "[1, 1]"), "seeds: seed 1 listed twice"},
      {with("seeds", "[-2]"), "seeds: must be in"},
      {with("edge_check", "exact"), "edge_check: must be midpoint or swept"},
      {with("footprint", "1.5"), "footprint: must be in (0, 1]"},
      {with("name", "[a, b]"), "name: expected a string"},
  };
  for (const auto& [yaml, expected] : cases) {
    const std::string message = error(yaml);
    EXPECT_NE(message.find(expected), std::string::npos)
        << "expected '" << expected << "' in: " << message;
    EXPECT_EQ(message.rfind("sweep.yaml", 0), 0u) << message;
  }
}

TEST_F(SweepConfigTest, NamesCannotLeaveTheOutputFolder) {
  // `name` becomes out/<name>: "../../x" wrote results two folders above out/.
  for (const char* name :
       {"../../x", "..", "/tmp/x", "a/b", "\"x y\"", ".hidden", "-rf", "a\\\\b", "\"\""}) {
    SCOPED_TRACE(name);
    try {
      parse(with("name", name));
      ADD_FAILURE() << "no error";
    } catch (const ParseError& e) {
      EXPECT_EQ(e.file(), "sweep.yaml");
      EXPECT_EQ(e.line(), 3);  // with() writes the keys sorted: agents, maps, name, ...
      EXPECT_NE(std::string(e.what()).find("name: '"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(parse(with("name", "study-slice_2.v1")).name, "study-slice_2.v1");
  // The default name is the file's stem: "...yaml" would give "..".
  testing::spit(dir_ / "...yaml", with("scenarios", "{dir: ., ids: [1]}"));
  try {
    loadSweepConfig(dir_ / "...yaml", environmentVariables());
    ADD_FAILURE() << "no error";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("set 'name:'"), std::string::npos) << e.what();
  }
}

TEST_F(SweepConfigTest, ScenariosMustNameTheirMap) {
  // The second agent of a-6-6's scenario 1 claims to be on b-6-6 (same size).
  const std::string scen = dir_ / "a-6-6-random-1.scen";
  Scenario s = loadMovingAiScenario(scen);
  s.entries[1].map = "b-6-6.map";
  saveMovingAiScenario(s, scen);
  try {
    parse(with("name", "x"));
    ADD_FAILURE() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), scen);
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(std::string(e.what()).find("'b-6-6.map' does not match the map 'a-6-6'"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(SweepConfigTest, YamlSyntaxErrorsNameTheLine) {
  try {
    parse("maps: [a\nresolutions: {\n");
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), "sweep.yaml");
    EXPECT_GT(e.line(), 0);
  }
}

TEST_F(SweepConfigTest, LoadsFilesRelativeToTheirFolder) {
  const std::string file = dir_ / "sub.yaml";
  testing::spit(file, with("scenarios", "{dir: ., ids: [1]}"));
  const SweepConfig c = loadSweepConfig(file, environmentVariables());
  EXPECT_EQ(c.maps.size(), 2u);
  EXPECT_THROW(loadSweepConfig(dir_ / "missing.yaml", environmentVariables()), ParseError);
}

}  // namespace
}  // namespace mrmp
