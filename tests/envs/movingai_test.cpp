#include "mrmp/envs/movingai.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "mrmp/error.hpp"
#include "test_support.hpp"

namespace mrmp {
namespace {

namespace fs = std::filesystem;

std::string dataFile(const std::string& name) { return (testing::dataDir() / name).string(); }

/// Passes when `f` throws a ParseError for `file` at `line` whose message names the file.
::testing::AssertionResult throwsParseError(const std::function<void()>& f, const std::string& file,
                                            int line) {
  try {
    f();
  } catch (const ParseError& e) {
    if (e.file() != file) {
      return ::testing::AssertionFailure() << "file() is '" << e.file() << "', not " << file;
    }
    if (e.line() != line) {
      return ::testing::AssertionFailure()
             << "line() is " << e.line() << ", not " << line << " (" << e.what() << ")";
    }
    if (std::string(e.what()).find(file) == std::string::npos) {
      return ::testing::AssertionFailure() << "message does not name the file: " << e.what();
    }
    return ::testing::AssertionSuccess() << e.what();
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "threw something else: " << e.what();
  }
  return ::testing::AssertionFailure() << "did not throw";
}

::testing::AssertionResult mapFails(const std::string& path, int line) {
  return throwsParseError([&] { loadMovingAiMap(path); }, path, line);
}

::testing::AssertionResult scenFails(const std::string& path, int line) {
  return throwsParseError([&] { loadMovingAiScenario(path); }, path, line);
}

/// A fresh folder per test, removed afterwards.
class MovingAiFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("mrmp_movingai_test_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Writes `text` byte for byte to `name` in the test folder and returns its path.
  std::string write(const std::string& name, const std::string& text) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

  fs::path dir_;
};

const char kHeader3x2[] = "type octile\nheight 2\nwidth 3\nmap\n";

TEST(MovingAiMap, LoadsOpenMap) {
  const GridMap map = loadMovingAiMap(dataFile("open-4x4.map"));
  EXPECT_EQ(map.width(), 4);
  EXPECT_EQ(map.height(), 4);
  EXPECT_EQ(map.numPassable(), 16u);
  EXPECT_EQ(map.name(), "open-4x4");
}

TEST(MovingAiMap, LoadsSingleRowMap) {
  const GridMap map = loadMovingAiMap(dataFile("corridor-1x6.map"));
  EXPECT_EQ(map.width(), 6);
  EXPECT_EQ(map.height(), 1);
  EXPECT_EQ(map.numPassable(), 6u);
}

TEST(MovingAiMap, ColumnsAreXRowsAreY) {
  const GridMap map = loadMovingAiMap(dataFile("twocells.map"));
  EXPECT_TRUE(map.blocked(0, 1));
  EXPECT_TRUE(map.blocked(1, 1));
  EXPECT_TRUE(map.passable(2, 1));
  EXPECT_TRUE(map.passable(0, 0));
  EXPECT_TRUE(map.passable(0, 2));
  EXPECT_EQ(map.numPassable(), 7u);
}

TEST(MovingAiMap, ReadsEveryCharacterKind) {
  const GridMap map = loadMovingAiMap(dataFile("blocked.map"));
  EXPECT_EQ(map.numPassable(), 20u);
  EXPECT_TRUE(map.passable(0, 0));
  EXPECT_TRUE(map.blocked(1, 0));
  EXPECT_TRUE(map.blocked(0, 1));
  EXPECT_TRUE(map.blocked(3, 4));   // T
  EXPECT_TRUE(map.passable(0, 4));  // S
  EXPECT_TRUE(map.passable(4, 4));  // G
}

TEST_F(MovingAiFiles, AcceptsCrlfAndOtherBlockedCharacters) {
  const std::string path =
      write("crlf.map", "type octile\r\nheight 2\r\nwidth 3\r\nmap\r\n.OW\r\nGS@\r\n\r\n");
  const GridMap map = loadMovingAiMap(path);
  EXPECT_EQ(map.width(), 3);
  EXPECT_EQ(map.height(), 2);
  EXPECT_TRUE(map.passable(0, 0));
  EXPECT_TRUE(map.blocked(1, 0));
  EXPECT_TRUE(map.blocked(2, 0));
  EXPECT_TRUE(map.passable(0, 1));
  EXPECT_TRUE(map.passable(1, 1));
  EXPECT_TRUE(map.blocked(2, 1));
  EXPECT_EQ(map.name(), "crlf");
}

TEST_F(MovingAiFiles, AcceptsTrailingEmptyLinesAndNoFinalNewline) {
  EXPECT_EQ(loadMovingAiMap(write("a.map", std::string(kHeader3x2) + "...\n...\n\n\n")).width(), 3);
  EXPECT_EQ(loadMovingAiMap(write("b.map", std::string(kHeader3x2) + "...\n...")).height(), 2);
}

TEST(MovingAiMap, MalformedSamplesNameTheLine) {
  EXPECT_TRUE(mapFails(dataFile("bad-header.map"), 3));
  EXPECT_TRUE(mapFails(dataFile("truncated.map"), 8));
  EXPECT_TRUE(mapFails(dataFile("bad-char.map"), 6));
}

TEST(MovingAiMap, MissingFileIsLineZero) { EXPECT_TRUE(mapFails(dataFile("no-such-file.map"), 0)); }

TEST_F(MovingAiFiles, MalformedMapsNameTheLine) {
  EXPECT_TRUE(mapFails(write("empty.map", ""), 0));
  EXPECT_TRUE(mapFails(write("type.map", "type hex\nheight 2\nwidth 3\nmap\n...\n...\n"), 1));
  EXPECT_TRUE(mapFails(write("nothing.map", "\n"), 1));
  EXPECT_TRUE(mapFails(write("order.map", "type octile\nwidth 3\nheight 2\nmap\n...\n...\n"), 2));
  EXPECT_TRUE(mapFails(write("nonnum.map", "type octile\nheight two\nwidth 3\nmap\n"), 2));
  EXPECT_TRUE(mapFails(write("zero.map", "type octile\nheight 2\nwidth 0\nmap\n"), 3));
  EXPECT_TRUE(mapFails(write("neg.map", "type octile\nheight -2\nwidth 3\nmap\n"), 2));
  EXPECT_TRUE(mapFails(write("extra.map", "type octile\nheight 2 3\nwidth 3\nmap\n"), 2));
  EXPECT_TRUE(mapFails(write("nomap.map", "type octile\nheight 2\nwidth 3\n...\n...\n"), 4));
  EXPECT_TRUE(mapFails(write("short-header.map", "type octile\nheight 2\n"), 3));
  EXPECT_TRUE(mapFails(write("no-rows.map", kHeader3x2), 5));
  EXPECT_TRUE(mapFails(write("short.map", std::string(kHeader3x2) + "...\n..\n"), 6));
  EXPECT_TRUE(mapFails(write("long.map", std::string(kHeader3x2) + "....\n...\n"), 5));
  EXPECT_TRUE(mapFails(write("gap.map", std::string(kHeader3x2) + "\n...\n...\n"), 5));
  EXPECT_TRUE(mapFails(write("more.map", std::string(kHeader3x2) + "...\n...\n...\n"), 7));
  EXPECT_TRUE(mapFails(write("char.map", std::string(kHeader3x2) + "...\n.#.\n"), 6));
  EXPECT_TRUE(mapFails(write("tab.map", std::string(kHeader3x2) + "...\n.\t.\n"), 6));
}

TEST(MovingAiScenario, LoadsSwapScenario) {
  const std::string path = dataFile("swap.scen");
  const Scenario scen = loadMovingAiScenario(path);
  EXPECT_EQ(scen.file, path);
  ASSERT_EQ(scen.entries.size(), 2u);
  const ScenarioEntry& a = scen.entries[0];
  EXPECT_EQ(a.bucket, 1);
  EXPECT_EQ(a.map, "corridor-1x6.map");
  EXPECT_EQ(a.map_width, 6);
  EXPECT_EQ(a.map_height, 1);
  EXPECT_EQ(a.start_x, 0);
  EXPECT_EQ(a.start_y, 0);
  EXPECT_EQ(a.goal_x, 5);
  EXPECT_EQ(a.goal_y, 0);
  EXPECT_DOUBLE_EQ(a.optimal_length, 5.0);
  EXPECT_EQ(a.line, 2);
  EXPECT_EQ(scen.entries[1].start_x, 5);
  EXPECT_EQ(scen.entries[1].goal_x, 0);
  EXPECT_EQ(scen.entries[1].line, 3);
  const auto agents = scenarioAgents(scen, loadMovingAiMap(dataFile("corridor-1x6.map")), 2);
  EXPECT_EQ(agents.size(), 2u);
}

TEST(MovingAiScenario, LoadsOpenScenario) {
  const Scenario scen = loadMovingAiScenario(dataFile("open-4x4.scen"));
  ASSERT_EQ(scen.entries.size(), 4u);
  EXPECT_NEAR(scen.entries[0].optimal_length, 3 * std::sqrt(2.0), 1e-7);
  const GridMap map = loadMovingAiMap(dataFile("open-4x4.map"));
  EXPECT_EQ(scenarioAgents(scen, map, 4).size(), 4u);
  const auto two = scenarioAgents(scen, map, 2);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[1].start_x, 3);
}

TEST_F(MovingAiFiles, ScenarioSpacingVersionAndEmptyLines) {
  const std::string path =
      write("spaces.scen",
            "version 1.0\r\n\r\n0 m.map 4 4  1 2   3 0 3.5\r\n\n0\tm.map\t4\t4\t0\t0\t1\t1\t1e0\n");
  const Scenario scen = loadMovingAiScenario(path);
  ASSERT_EQ(scen.entries.size(), 2u);
  EXPECT_EQ(scen.entries[0].line, 3);
  EXPECT_EQ(scen.entries[0].start_x, 1);
  EXPECT_EQ(scen.entries[0].start_y, 2);
  EXPECT_EQ(scen.entries[0].goal_x, 3);
  EXPECT_DOUBLE_EQ(scen.entries[0].optimal_length, 3.5);
  EXPECT_EQ(scen.entries[1].line, 5);
  const Scenario header_only = loadMovingAiScenario(write("header.scen", "version 1\n"));
  EXPECT_TRUE(header_only.entries.empty());
}

TEST(MovingAiScenario, MalformedSamplesNameTheLine) {
  EXPECT_TRUE(scenFails(dataFile("bad-fields.scen"), 3));
  EXPECT_TRUE(scenFails(dataFile("no-version.scen"), 1));
  EXPECT_TRUE(scenFails(dataFile("no-such-file.scen"), 0));
}

TEST_F(MovingAiFiles, MalformedScenariosNameTheLine) {
  const std::string ok = "1\tm.map\t4\t4\t0\t0\t1\t1\t1.41421356\n";
  EXPECT_TRUE(scenFails(write("empty.scen", ""), 0));
  EXPECT_TRUE(scenFails(write("v2.scen", "version 2\n" + ok), 1));
  EXPECT_TRUE(
      scenFails(write("ten.scen", "version 1\n" + ok + "1\tm.map\t4\t4\t0\t0\t1\t1\t1\t9\n"), 3));
  EXPECT_TRUE(
      scenFails(write("x.scen", "version 1\n" + ok + "\n1\tm.map\t4\t4\tx\t0\t1\t1\t1\n"), 4));
  EXPECT_TRUE(scenFails(write("neg.scen", "version 1\n1\tm.map\t4\t4\t0\t-1\t1\t1\t1\n"), 2));
  EXPECT_TRUE(scenFails(write("len.scen", "version 1\n1\tm.map\t4\t4\t0\t0\t1\t1\tabc\n"), 2));
  EXPECT_TRUE(scenFails(write("frac.scen", "version 1\n1\tm.map\t4.5\t4\t0\t0\t1\t1\t1\n"), 2));
  EXPECT_TRUE(scenFails(write("w0.scen", "version 1\n1\tm.map\t0\t4\t0\t0\t1\t1\t1\n"), 2));
}

/// Runs scenarioAgents on a scenario written from `lines` against open-4x4.map.
class ScenarioAgents : public MovingAiFiles {
 protected:
  Scenario scenario(const std::vector<std::string>& lines) const {
    std::string text = "version 1\n";
    for (const auto& l : lines) text += l + "\n";
    return loadMovingAiScenario(write("agents.scen", text));
  }
  ::testing::AssertionResult fails(const std::vector<std::string>& lines, int agents, int line,
                                   const std::string& fragment,
                                   const std::string& map_name = "blocked.map") const {
    const Scenario scen = scenario(lines);
    const GridMap map = loadMovingAiMap(dataFile(map_name));
    try {
      scenarioAgents(scen, map, agents);
    } catch (const ParseError& e) {
      const std::string what = e.what();
      if (e.line() != line || e.file() != scen.file || what.find(scen.file) == std::string::npos ||
          what.find(fragment) == std::string::npos) {
        return ::testing::AssertionFailure() << "line " << e.line() << ": " << what;
      }
      return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure() << "did not throw";
  }
};

// blocked.map: (0,0) isolated but passable; (1,0), (0,1), (3,1), (2,2), (3,4) blocked.
TEST_F(ScenarioAgents, TooManyOrTooFew) {
  const std::vector<std::string> one = {"0\tblocked.map\t5\t5\t2\t0\t4\t0\t2"};
  EXPECT_TRUE(fails(one, 2, 0, "asks for 2 agents but the file has 1"));
  EXPECT_TRUE(fails(one, 0, 0, "asks for 0 agents"));
}

TEST_F(ScenarioAgents, BlockedOrOutsideStartAndGoal) {
  const std::string good = "0\tblocked.map\t5\t5\t2\t0\t4\t0\t2";
  EXPECT_TRUE(fails({good, "0\tblocked.map\t5\t5\t3\t1\t4\t0\t2"}, 2, 3,
                    "start (3, 1) of agent 1 is on a blocked cell"));
  EXPECT_TRUE(fails({good, "0\tblocked.map\t5\t5\t4\t1\t2\t2\t2"}, 2, 3,
                    "goal (2, 2) of agent 1 is on a blocked cell"));
  EXPECT_TRUE(fails({"0\tblocked.map\t5\t5\t5\t0\t4\t0\t2"}, 1, 2, "start (5, 0) of agent 0"));
  EXPECT_TRUE(fails({"0\tblocked.map\t5\t5\t4\t0\t4\t7\t2"}, 1, 2, "goal (4, 7) of agent 0"));
}

TEST_F(ScenarioAgents, DuplicateStartOrGoal) {
  EXPECT_TRUE(fails({"0\tblocked.map\t5\t5\t2\t0\t4\t0\t2", "0\tblocked.map\t5\t5\t4\t4\t3\t0\t2",
                     "0\tblocked.map\t5\t5\t2\t0\t4\t2\t2"},
                    3, 4, "agent 2 has the same start (2, 0) as agent 0 (line 2)"));
  EXPECT_TRUE(fails({"0\tblocked.map\t5\t5\t2\t0\t4\t0\t2", "0\tblocked.map\t5\t5\t4\t4\t4\t0\t2"},
                    2, 3, "agent 1 has the same goal (4, 0) as agent 0 (line 2)"));
}

TEST_F(ScenarioAgents, OnlyTheRequestedAgentsAreChecked) {
  const Scenario scen =
      scenario({"0\tblocked.map\t5\t5\t2\t0\t4\t0\t2", "0\tblocked.map\t5\t5\t3\t1\t4\t0\t2"});
  EXPECT_EQ(scenarioAgents(scen, loadMovingAiMap(dataFile("blocked.map")), 1).size(), 1u);
}

TEST_F(ScenarioAgents, SizeMismatch) {
  EXPECT_TRUE(fails({"0\tblocked.map\t5\t5\t2\t0\t4\t0\t2", "0\tblocked.map\t4\t5\t4\t4\t3\t0\t2"},
                    2, 3, "does not match"));
}

TEST_F(ScenarioAgents, TheMapColumnMustNameTheMap) {
  const std::string good = "0\tblocked.map\t5\t5\t2\t0\t4\t0\t2";
  EXPECT_TRUE(fails({good, "0\trandom-32-32-10.map\t5\t5\t4\t4\t3\t0\t2"}, 2, 3,
                    "map name 'random-32-32-10.map' does not match the map 'blocked'"));
  EXPECT_TRUE(fails({"0\tblocked-2.map\t5\t5\t2\t0\t4\t0\t2"}, 1, 2, "'blocked-2.map'"));
  // Only the requested agents' lines count.
  const Scenario two = scenario({good, "0\tother.map\t5\t5\t4\t4\t3\t0\t2"});
  const GridMap map = loadMovingAiMap(dataFile("blocked.map"));
  EXPECT_EQ(scenarioAgents(two, map, 1).size(), 1u);
  // The file name decides, not the folder (either separator).
  const Scenario folders = scenario({"0\tmaps/blocked.map\t5\t5\t2\t0\t4\t0\t2",
                                     "0\tC:\\maps\\blocked.map\t5\t5\t4\t4\t3\t0\t2"});
  EXPECT_EQ(scenarioAgents(folders, map, 2).size(), 2u);
  // A scenario built in memory (no file) names no map of its own.
  Scenario memory = two;
  memory.file.clear();
  EXPECT_EQ(scenarioAgents(memory, map, 2).size(), 2u);
}

TEST(MovingAiScenario, MapNamesComparedByFileStem) {
  EXPECT_EQ(scenarioMapName("room-8x8.map"), "room-8x8");
  EXPECT_EQ(scenarioMapName("maps/room-8x8.map"), "room-8x8");
  EXPECT_EQ(scenarioMapName("a\\b\\room.map"), "room");
  EXPECT_EQ(scenarioMapName("room"), "room");
  EXPECT_EQ(scenarioMapName("den.312d.map"), "den.312d");
  Scenario scen;
  scen.file = "s.scen";
  scen.entries.push_back({0, "x.map", 4, 4, 0, 0, 1, 1, 1.0, 2});
  scen.entries.push_back({0, "y.map", 4, 4, 1, 0, 1, 2, 1.0, 3});
  EXPECT_TRUE(throwsParseError([&] { checkScenarioMap(scen, "x"); }, "s.scen", 3));
  EXPECT_NO_THROW(checkScenarioMap(scen, "x", 1));
  EXPECT_TRUE(throwsParseError([&] { checkScenarioMap(scen, "y"); }, "s.scen", 2));
}

TEST(MovingAiBenchmark, EveryStudyScenarioNamesItsMap) {
  MRMP_REQUIRE_MOVINGAI(dir);
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir / "scen-random")) {
    const std::string stem = entry.path().stem().string();  // <map>-random-<id>
    const std::size_t cut = stem.rfind("-random-");
    ASSERT_NE(cut, std::string::npos) << stem;
    EXPECT_NO_THROW(
        checkScenarioMap(loadMovingAiScenario(entry.path().string()), stem.substr(0, cut)))
        << entry.path();
    ++files;
  }
  EXPECT_EQ(files, 27 * 25);
}

TEST_F(MovingAiFiles, SaveLoadRoundTrip) {
  GridMap map(5, 3);
  map.setBlocked(0, 0);
  map.setBlocked(4, 2);
  map.setBlocked(2, 1);
  const std::string map_path = (dir_ / "round.map").string();
  saveMovingAiMap(map, map_path);
  const GridMap again = loadMovingAiMap(map_path);
  ASSERT_EQ(again.width(), 5);
  ASSERT_EQ(again.height(), 3);
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 5; ++x) EXPECT_EQ(again.blocked(x, y), map.blocked(x, y)) << x << "," << y;
  }

  Scenario scen;
  scen.entries.push_back({3, "round.map", 5, 3, 1, 0, 3, 2, 12.72792206, 0});
  scen.entries.push_back({0, "round.map", 5, 3, 4, 0, 0, 2, 1.0 / 3.0, 0});
  const std::string scen_path = (dir_ / "round.scen").string();
  saveMovingAiScenario(scen, scen_path);
  const Scenario loaded = loadMovingAiScenario(scen_path);
  ASSERT_EQ(loaded.entries.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const ScenarioEntry& a = scen.entries[i];
    const ScenarioEntry& b = loaded.entries[i];
    EXPECT_EQ(a.bucket, b.bucket);
    EXPECT_EQ(a.map, b.map);
    EXPECT_EQ(a.map_width, b.map_width);
    EXPECT_EQ(a.map_height, b.map_height);
    EXPECT_EQ(a.start_x, b.start_x);
    EXPECT_EQ(a.start_y, b.start_y);
    EXPECT_EQ(a.goal_x, b.goal_x);
    EXPECT_EQ(a.goal_y, b.goal_y);
    EXPECT_NEAR(a.optimal_length, b.optimal_length, 1e-8);
    EXPECT_EQ(b.line, int(i) + 2);
  }
  std::ifstream in(scen_path);
  std::string first, second;
  std::getline(in, first);
  std::getline(in, second);
  EXPECT_EQ(first, "version 1");
  EXPECT_EQ(second, "3\tround.map\t5\t3\t1\t0\t3\t2\t12.72792206");
}

TEST_F(MovingAiFiles, SaveToUnwritablePathThrowsInputError) {
  const std::string path = (dir_ / "missing-dir" / "x.map").string();
  try {
    saveMovingAiMap(GridMap(2, 2), path);
    FAIL() << "did not throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
  }
  EXPECT_THROW(saveMovingAiScenario(Scenario{}, path), InputError);
}

TEST(MovingAiBenchmark, LoadsAllStudyMapsAndFirstScenarios) {
  MRMP_REQUIRE_MOVINGAI(dir);
  std::vector<fs::path> maps;
  for (const auto& entry : fs::directory_iterator(dir / "maps")) {
    if (entry.path().extension() == ".map") maps.push_back(entry.path());
  }
  EXPECT_EQ(maps.size(), 27u);
  for (const fs::path& path : maps) {
    SCOPED_TRACE(path.string());
    const GridMap map = loadMovingAiMap(path.string());
    const std::string name = path.stem().string();
    EXPECT_EQ(map.name(), name);
    EXPECT_GT(map.numPassable(), 0u);
    const Scenario scen =
        loadMovingAiScenario((dir / "scen-random" / (name + "-random-1.scen")).string());
    ASSERT_FALSE(scen.entries.empty());
    EXPECT_EQ(scen.entries[0].map, name + ".map");
    const auto agents = scenarioAgents(scen, map, int(scen.entries.size()));
    EXPECT_EQ(agents.size(), scen.entries.size());
    if (name == "Berlin_1_256") {
      EXPECT_EQ(map.width(), 256);
      EXPECT_EQ(map.height(), 256);
    } else if (name == "brc202d") {
      // The header says "height 481" then "width 530".
      EXPECT_EQ(map.width(), 530);
      EXPECT_EQ(map.height(), 481);
    } else if (name == "den312d") {
      EXPECT_EQ(map.width(), 65);
      EXPECT_EQ(map.height(), 81);
    } else if (name == "empty-8-8") {
      EXPECT_EQ(map.numPassable(), 64u);
      EXPECT_EQ(agents.size(), 32u);
    } else if (name == "w_woundedcoast") {
      EXPECT_EQ(map.width(), 642);
      EXPECT_EQ(map.height(), 578);
    }
  }
}

}  // namespace
}  // namespace mrmp
