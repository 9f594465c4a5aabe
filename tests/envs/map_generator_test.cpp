#include "mrmp/envs/map_generator.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "mrmp/envs/movingai.hpp"
#include "mrmp/error.hpp"
#include "test_support.hpp"

namespace mrmp {
namespace {

namespace fs = std::filesystem;

/// The cells of the 4-connected component of (x, y), as y * width + x.
std::set<int> componentOf(const GridMap& map, int x, int y) {
  std::set<int> seen;
  if (map.blocked(x, y)) return seen;
  std::vector<std::pair<int, int>> stack = {{x, y}};
  seen.insert(y * map.width() + x);
  while (!stack.empty()) {
    const auto [cx, cy] = stack.back();
    stack.pop_back();
    const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
    for (int d = 0; d < 4; ++d) {
      const int ax = cx + dx[d], ay = cy + dy[d];
      if (map.passable(ax, ay) && seen.insert(ay * map.width() + ax).second) {
        stack.emplace_back(ax, ay);
      }
    }
  }
  return seen;
}

/// Whether the passable cells of `map` form one non-empty 4-connected component.
bool connected(const GridMap& map) {
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      if (map.passable(x, y)) return componentOf(map, x, y).size() == map.numPassable();
    }
  }
  return false;
}

/// The map as rows of '.' and '@'.
std::string text(const GridMap& map) {
  std::string s;
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) s += map.blocked(x, y) ? '@' : '.';
    s += '\n';
  }
  return s;
}

std::string text(const Scenario& scen) {
  std::ostringstream s;
  for (const auto& e : scen.entries) {
    s << e.bucket << ' ' << e.map << ' ' << e.map_width << ' ' << e.map_height << ' ' << e.start_x
      << ' ' << e.start_y << ' ' << e.goal_x << ' ' << e.goal_y << ' ' << e.optimal_length << '\n';
  }
  return s.str();
}

MapGenParams params(MapKind kind, int width, int height, std::uint64_t seed) {
  MapGenParams p;
  p.kind = kind;
  p.width = width;
  p.height = height;
  p.seed = seed;
  return p;
}

const MapKind kKinds[] = {MapKind::Empty, MapKind::Random, MapKind::Room, MapKind::Maze};

TEST(MapGenerator, ParsesKinds) {
  EXPECT_EQ(parseMapKind("empty"), MapKind::Empty);
  EXPECT_EQ(parseMapKind("random"), MapKind::Random);
  EXPECT_EQ(parseMapKind("room"), MapKind::Room);
  EXPECT_EQ(parseMapKind("maze"), MapKind::Maze);
  EXPECT_THROW(parseMapKind("Maze"), InputError);
  EXPECT_THROW(parseMapKind(""), InputError);
  for (MapKind k : kKinds) EXPECT_EQ(parseMapKind(mapKindName(k)), k);
}

TEST(MapGenerator, RejectsBadParameters) {
  EXPECT_THROW(generateMap(params(MapKind::Empty, 1, 10, 1)), InputError);
  EXPECT_THROW(generateMap(params(MapKind::Empty, 10, 0, 1)), InputError);
  EXPECT_THROW(generateMap(params(MapKind::Empty, 5000, 10, 1)), InputError);
  MapGenParams p = params(MapKind::Random, 10, 10, 1);
  p.obstacles_pct = 91;
  EXPECT_THROW(generateMap(p), InputError);
  p.obstacles_pct = -1;
  EXPECT_THROW(generateMap(p), InputError);
  p.obstacles_pct = std::nan("");
  EXPECT_THROW(generateMap(p), InputError);
  p = params(MapKind::Room, 10, 10, 1);
  p.room_size = 0;
  EXPECT_THROW(generateMap(p), InputError);
  p = params(MapKind::Maze, 10, 10, 1);
  p.corridor_width = 0;
  EXPECT_THROW(generateMap(p), InputError);
}

TEST(MapGenerator, NamesLikeMovingAi) {
  EXPECT_EQ(generateMap(params(MapKind::Empty, 32, 32, 1)).name(), "empty-32-32");
  EXPECT_EQ(generateMap(params(MapKind::Random, 32, 32, 1)).name(), "random-32-32-20");
  EXPECT_EQ(generateMap(params(MapKind::Room, 32, 32, 1)).name(), "room-32-32-7");
  EXPECT_EQ(generateMap(params(MapKind::Maze, 32, 32, 1)).name(), "maze-32-32-2");
  MapGenParams p = params(MapKind::Random, 16, 8, 1);
  p.obstacles_pct = 12.5;
  EXPECT_EQ(generateMap(p).name(), "random-16-8-12.5");
}

TEST(MapGenerator, EmptyIsAllPassable) {
  const GridMap map = generateMap(params(MapKind::Empty, 7, 3, 1));
  EXPECT_EQ(map.width(), 7);
  EXPECT_EQ(map.height(), 3);
  EXPECT_EQ(map.numPassable(), 21u);
}

TEST(MapGenerator, SameSeedSameMapOtherSeedOtherMap) {
  for (MapKind k : {MapKind::Random, MapKind::Room, MapKind::Maze}) {
    const std::string a = text(generateMap(params(k, 40, 30, 7)));
    EXPECT_EQ(a, text(generateMap(params(k, 40, 30, 7))));
    EXPECT_NE(a, text(generateMap(params(k, 40, 30, 8))));
  }
}

TEST(MapGenerator, EveryKindIsConnected) {
  const std::pair<int, int> sizes[] = {{2, 2}, {3, 7}, {16, 16}, {33, 20}, {64, 64}};
  for (MapKind k : kKinds) {
    for (const auto& [w, h] : sizes) {
      for (std::uint64_t seed : {1u, 2u, 99u}) {
        const GridMap map = generateMap(params(k, w, h, seed));
        EXPECT_EQ(map.width(), w);
        EXPECT_EQ(map.height(), h);
        EXPECT_TRUE(connected(map)) << map.name() << " seed " << seed << "\n" << text(map);
      }
    }
  }
}

TEST(MapGenerator, RoomAndMazeParametersStayConnected) {
  for (int n : {1, 2, 3, 5, 15, 40}) {
    MapGenParams room = params(MapKind::Room, 37, 29, std::uint64_t(n));
    room.room_size = n;
    EXPECT_TRUE(connected(generateMap(room))) << "room size " << n;
    MapGenParams maze = params(MapKind::Maze, 37, 29, std::uint64_t(n));
    maze.corridor_width = n;
    EXPECT_TRUE(connected(generateMap(maze))) << "corridor width " << n;
  }
}

TEST(MapGenerator, RandomHasTheRequestedObstacleCount) {
  for (double pct : {0.0, 10.0, 20.0, 33.3, 50.0, 75.0, 90.0}) {
    for (std::uint64_t seed : {1u, 5u}) {
      MapGenParams p = params(MapKind::Random, 32, 24, seed);
      p.obstacles_pct = pct;
      const GridMap map = generateMap(p);
      const long long cells = 32 * 24;
      EXPECT_EQ(cells - (long long)map.numPassable(), std::llround(pct / 100.0 * cells)) << pct;
      EXPECT_TRUE(connected(map)) << pct;
    }
  }
  MapGenParams tiny = params(MapKind::Random, 2, 2, 3);
  tiny.obstacles_pct = 90;
  EXPECT_EQ(generateMap(tiny).numPassable(), 1u);  // 3.6 rounds to 4, capped at all but one
}

TEST(MapGenerator, RoomWallsFollowTheMovingAiLayout) {
  MapGenParams p = params(MapKind::Room, 32, 32, 4);
  p.room_size = 7;
  const GridMap map = generateMap(p);
  for (int i = 0; i < 32; ++i) {
    EXPECT_TRUE(map.blocked(i, 0));
    EXPECT_TRUE(map.blocked(0, i));
  }
  for (int y = 1; y < 32; ++y) {
    for (int x = 1; x < 32; ++x) {
      if (x % 8 != 0 && y % 8 != 0) {
        EXPECT_TRUE(map.passable(x, y)) << x << "," << y;
      }
      if (x % 8 == 0 && y % 8 == 0) {
        EXPECT_TRUE(map.blocked(x, y)) << x << "," << y;
      }
    }
  }
}

TEST(MapGenerator, MazeIsPerfect) {
  // In a perfect maze the maze cells and opened walls form a tree: with c = 1 every passable
  // cell is a node and there is exactly one edge fewer than nodes.
  MapGenParams p = params(MapKind::Maze, 21, 15, 11);
  p.corridor_width = 1;
  const GridMap map = generateMap(p);
  int edges = 0;
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      if (map.passable(x, y) && map.passable(x + 1, y)) ++edges;
      if (map.passable(x, y) && map.passable(x, y + 1)) ++edges;
    }
  }
  EXPECT_EQ(std::size_t(edges) + 1, map.numPassable());
  EXPECT_TRUE(connected(map));
}

/// Checks everything generateScenario promises.
void expectValidScenario(const GridMap& map, const Scenario& scen, int agents) {
  ASSERT_EQ(int(scen.entries.size()), agents);
  std::set<std::pair<int, int>> starts, goals;
  for (const ScenarioEntry& e : scen.entries) {
    EXPECT_EQ(e.map_width, map.width());
    EXPECT_EQ(e.map_height, map.height());
    EXPECT_TRUE(map.passable(e.start_x, e.start_y));
    EXPECT_TRUE(map.passable(e.goal_x, e.goal_y));
    EXPECT_TRUE(e.start_x != e.goal_x || e.start_y != e.goal_y);
    EXPECT_TRUE(starts.insert({e.start_x, e.start_y}).second);
    EXPECT_TRUE(goals.insert({e.goal_x, e.goal_y}).second);
    EXPECT_TRUE(componentOf(map, e.start_x, e.start_y).count(e.goal_y * map.width() + e.goal_x));
    EXPECT_GE(e.optimal_length, 1.0);
    EXPECT_EQ(e.bucket, int(std::floor(e.optimal_length / 4.0)));
  }
}

TEST(ScenarioGenerator, ValidOnEveryKind) {
  for (MapKind k : kKinds) {
    const GridMap map = generateMap(params(k, 32, 32, 3));
    const Scenario scen = generateScenario(map, map.name() + ".map", 50, 3);
    expectValidScenario(map, scen, 50);
    EXPECT_EQ(scen.entries[0].map, map.name() + ".map");
    EXPECT_EQ(scen.entries[0].line, 2);
  }
}

TEST(ScenarioGenerator, DeterministicPerSeed) {
  const GridMap map = generateMap(params(MapKind::Random, 32, 32, 1));
  const std::string a = text(generateScenario(map, "m.map", 40, 5));
  EXPECT_EQ(a, text(generateScenario(map, "m.map", 40, 5)));
  EXPECT_NE(a, text(generateScenario(map, "m.map", 40, 6)));
}

TEST(ScenarioGenerator, FillsEveryCell) {
  // As many agents as cells: the goals must be a derangement of the starts.
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const GridMap map = generateMap(params(MapKind::Empty, 3, 2, 1));
    expectValidScenario(map, generateScenario(map, "m.map", 6, seed), 6);
  }
  const GridMap corridor = loadMovingAiMap((testing::dataDir() / "corridor-1x6.map").string());
  expectValidScenario(corridor, generateScenario(corridor, "c.map", 6, 4), 6);
}

TEST(ScenarioGenerator, SkipsIsolatedCellsAndCountsCapacity) {
  const GridMap map = loadMovingAiMap((testing::dataDir() / "blocked.map").string());
  // 20 passable cells, one of them isolated: room for 19 agents.
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Scenario scen = generateScenario(map, "blocked.map", 19, seed);
    expectValidScenario(map, scen, 19);
    for (const auto& e : scen.entries) EXPECT_FALSE(e.start_x == 0 && e.start_y == 0);
  }
  EXPECT_THROW(generateScenario(map, "blocked.map", 20, 1), InputError);
  EXPECT_THROW(generateScenario(map, "blocked.map", 0, 1), InputError);
}

TEST(ScenarioGenerator, OctileLengths) {
  const GridMap open = generateMap(params(MapKind::Empty, 4, 4, 1));
  const GridMap two = loadMovingAiMap((testing::dataDir() / "twocells.map").string());
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    for (const auto& e : generateScenario(open, "o.map", 16, seed).entries) {
      const int dx = std::abs(e.goal_x - e.start_x), dy = std::abs(e.goal_y - e.start_y);
      EXPECT_NEAR(e.optimal_length, std::abs(dx - dy) + std::min(dx, dy) * std::sqrt(2.0), 1e-8);
    }
    for (const auto& e : generateScenario(two, "t.map", 7, seed).entries) {
      // No corner cutting around the wall: (0,0) to (0,2) is 6 straight moves.
      if (e.start_x == 0 && e.start_y == 0 && e.goal_x == 0 && e.goal_y == 2) {
        EXPECT_DOUBLE_EQ(e.optimal_length, 6.0);
      }
      if (e.start_x == 1 && e.start_y == 0 && e.goal_x == 2 && e.goal_y == 1) {
        EXPECT_DOUBLE_EQ(e.optimal_length, 2.0);
      }
    }
  }
}

TEST(OctileDistance, CornersAndUnreachableCells) {
  const GridMap two = loadMovingAiMap((testing::dataDir() / "twocells.map").string());
  EXPECT_DOUBLE_EQ(octileDistance(two, 0, 0, 0, 2), 6.0);
  EXPECT_DOUBLE_EQ(octileDistance(two, 0, 0, 0, 0), 0.0);
  EXPECT_DOUBLE_EQ(octileDistance(two, 0, 0, 2, 2), 4.0);  // (1,1) blocks both diagonals
  EXPECT_EQ(octileDistance(two, 0, 0, 0, 1), -1.0);
  EXPECT_EQ(octileDistance(two, 0, 0, 3, 0), -1.0);
  const GridMap blocked = loadMovingAiMap((testing::dataDir() / "blocked.map").string());
  EXPECT_EQ(octileDistance(blocked, 0, 0, 4, 4), -1.0);
  EXPECT_DOUBLE_EQ(octileDistance(blocked, 2, 0, 4, 4), 6.0);
  EXPECT_DOUBLE_EQ(octileDistance(blocked, 0, 3, 2, 4), 1.0 + 1.414213562);
  EXPECT_DOUBLE_EQ(octileDistance(blocked, 4, 3, 3, 2), 1.414213562);
}

TEST(OctileDistance, ReproducesTheMovingAiScenarios) {
  MRMP_REQUIRE_MOVINGAI(dir);
  for (const char* name :
       {"maze-32-32-2", "room-64-64-8", "random-64-64-20", "den312d", "Berlin_1_256", "lak303d"}) {
    const GridMap map = loadMovingAiMap((dir / "maps" / (std::string(name) + ".map")).string());
    const Scenario scen = loadMovingAiScenario(
        (dir / "scen-random" / (std::string(name) + "-random-1.scen")).string());
    for (std::size_t i = 0; i < scen.entries.size() && i < 25; ++i) {
      const ScenarioEntry& e = scen.entries[i];
      const double d = octileDistance(map, e.start_x, e.start_y, e.goal_x, e.goal_y);
      char mine[32], theirs[32];
      std::snprintf(mine, sizeof mine, "%.8f", d);
      std::snprintf(theirs, sizeof theirs, "%.8f", e.optimal_length);
      EXPECT_STREQ(mine, theirs) << name << " line " << e.line;
      EXPECT_EQ(int(std::floor(d / 4.0)), e.bucket) << name << " line " << e.line;
    }
  }
}

TEST(ScenarioGenerator, WrittenAndReloadedIsEqual) {
  const fs::path dir =
      fs::temp_directory_path() / ("mrmp_map_generator_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  MapGenParams p = params(MapKind::Room, 40, 24, 9);
  p.room_size = 5;
  const GridMap map = generateMap(p);
  const std::string map_path = (dir / "room.map").string();
  saveMovingAiMap(map, map_path);
  const GridMap map_again = loadMovingAiMap(map_path);
  EXPECT_EQ(text(map), text(map_again));

  const Scenario scen = generateScenario(map, "room.map", 30, 9);
  const std::string scen_path = (dir / "room.scen").string();
  saveMovingAiScenario(scen, scen_path);
  const Scenario again = loadMovingAiScenario(scen_path);
  ASSERT_EQ(again.entries.size(), scen.entries.size());
  for (std::size_t i = 0; i < scen.entries.size(); ++i) {
    const ScenarioEntry& a = scen.entries[i];
    const ScenarioEntry& b = again.entries[i];
    EXPECT_EQ(a.bucket, b.bucket);
    EXPECT_EQ(a.map, b.map);
    EXPECT_EQ(a.start_x, b.start_x);
    EXPECT_EQ(a.start_y, b.start_y);
    EXPECT_EQ(a.goal_x, b.goal_x);
    EXPECT_EQ(a.goal_y, b.goal_y);
    EXPECT_NEAR(a.optimal_length, b.optimal_length, 1e-8);
    EXPECT_EQ(a.line, b.line);
  }
  EXPECT_EQ(scenarioAgents(again, map_again, 30).size(), 30u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mrmp
