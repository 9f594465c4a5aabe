#pragma once
/// \file
/// Readers and writers of the MovingAI MAPF benchmark formats (.map octile grids, .scen files).

#include <cstddef>
#include <string>
#include <vector>

#include "mrmp/grid_map.hpp"

namespace mrmp {

/// Reads an octile .map file: `type octile`, `height H`, `width W`, `map`, then H rows of W
/// characters. `.`, `G`, `S` are passable; `@`, `O`, `T`, `W` are blocked. CRLF line ends are
/// accepted. The map's name is the file name without extension.
/// Throws ParseError naming the file and line for a missing, empty or malformed file.
GridMap loadMovingAiMap(const std::string& path);

/// Writes `map` as an octile .map file (`.` passable, `@` blocked). Throws InputError if the file
/// cannot be written.
void saveMovingAiMap(const GridMap& map, const std::string& path);

/// One line of a .scen file: `bucket map width height sx sy gx gy optimal_length`.
struct ScenarioEntry {
  int bucket = 0;
  std::string map;  ///< map file name as written in the scenario
  int map_width = 0;
  int map_height = 0;
  int start_x = 0;
  int start_y = 0;
  int goal_x = 0;
  int goal_y = 0;
  double optimal_length = 0.0;
  int line = 0;  ///< 1-based line in the file
};

/// A parsed .scen file.
struct Scenario {
  std::string file;                    ///< the path it was read from
  std::vector<ScenarioEntry> entries;  ///< in file order
};

/// Reads a `version 1` .scen file (tab- or space-separated fields).
/// Throws ParseError naming the file and line for a missing, empty or malformed file.
Scenario loadMovingAiScenario(const std::string& path);

/// Writes a `version 1` .scen file. Throws InputError if the file cannot be written.
void saveMovingAiScenario(const Scenario& scenario, const std::string& path);

/// The map a scenario's map column names: its file name without folder and extension
/// ("maps/room-8x8.map" and "room-8x8.map" name "room-8x8", as GridMap::name() does).
std::string scenarioMapName(const std::string& column);

/// Checks that the first `entries` entries of `scenario` (all by default) name the map
/// `map_name` (a map file stem, e.g. GridMap::name()) in their map column, compared by
/// scenarioMapName. Throws ParseError naming the scenario file, the first mismatching line and
/// both names. Entries with an empty column and an empty `map_name` are not checked.
void checkScenarioMap(const Scenario& scenario, const std::string& map_name,
                      std::size_t entries = std::size_t(-1));

/// The first `agents` entries of `scenario`, checked against `map`: enough entries, the map
/// column naming `map` (checkScenarioMap, for a scenario read from a file: non-empty `file`),
/// map size as declared, starts and goals on passable cells, no two agents with the same start
/// or the same goal. Throws ParseError naming the scenario file and the offending line.
std::vector<ScenarioEntry> scenarioAgents(const Scenario& scenario, const GridMap& map, int agents);

}  // namespace mrmp
