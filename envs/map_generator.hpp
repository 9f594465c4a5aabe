#pragma once
/// \file
/// Deterministic generators of MovingAI-style grid maps and scenarios.
///
/// Every generator draws from a std::mt19937_64 seeded with the given seed and turns its raw
/// 64-bit output into bounded integers itself (no std::*_distribution, whose output differs
/// between standard libraries), so one seed gives the same map and scenario on every platform.
/// Every generated map has its passable cells in one 4-connected component.

#include <cstdint>
#include <string>

#include "mrmp/envs/movingai.hpp"
#include "mrmp/grid_map.hpp"

namespace mrmp {

/// The families of generated maps, after the MovingAI MAPF benchmark.
enum class MapKind {
  Empty,   ///< no obstacles (MovingAI empty-W-H)
  Random,  ///< obstacles on random cells (MovingAI random-W-H-pct)
  Room,    ///< square rooms joined by one-cell doors (MovingAI room-W-H-n)
  Maze,    ///< a perfect maze with corridors of a given width (MovingAI maze-W-H-c)
};

/// Parses "empty", "random", "room" or "maze". Throws InputError for anything else.
MapKind parseMapKind(const std::string& text);

/// The lowercase name of `kind` ("empty", "random", "room", "maze").
std::string mapKindName(MapKind kind);

/// What generateMap builds.
struct MapGenParams {
  MapKind kind = MapKind::Empty;  ///< the map family
  int width = 32;                 ///< columns, in [2, 4096]
  int height = 32;                ///< rows, in [2, 4096]
  double obstacles_pct = 20.0;    ///< Random only: percentage of blocked cells, in [0, 90]
  int room_size = 7;              ///< Room only: inner side of a room in cells, in [1, 4096]
  int corridor_width = 2;         ///< Maze only: corridor width in cells, in [1, 4096]
  std::uint64_t seed = 1;         ///< seed of the random draws (unused by Empty)
};

/// Builds a map; its passable cells always form one 4-connected component.
///
/// - Empty: every cell passable.
/// - Random: exactly round(obstacles_pct% of the cells) blocked (at most all cells but one).
///   Cells are tried in a seeded random order and an obstacle is kept only if the passable cells
///   stay connected; cells rejected once are tried again in later passes, so the requested count
///   is always reached.
/// - Room: walls one cell thick on the lines x, y = 0, n+1, 2(n+1)... (n = room_size), so rooms
///   of n x n cells (the last row and column of rooms is cut by the map edge, as in MovingAI).
///   A seeded random spanning tree of the rooms gets one-cell doors, and each other pair of
///   neighbouring rooms gets a door with probability 1/4.
/// - Maze: the same layout with c = corridor_width: c x c maze cells separated by walls one cell
///   thick, as in the MovingAI maze-W-H-c maps; a randomized depth-first search opens the walls
///   of a spanning tree, giving a perfect maze (exactly one path between two maze cells).
///
/// The map is named like MovingAI: "empty-W-H", "random-W-H-pct", "room-W-H-n", "maze-W-H-c",
/// where n is room_size (the inner side; MovingAI's room-64-64-8 has 7 x 7 rooms, that is
/// room_size 7) and c is corridor_width.
/// Throws InputError for parameters outside the ranges above.
GridMap generateMap(const MapGenParams& params);

/// The MovingAI octile shortest-path length from (sx, sy) to (gx, gy): 8-connected moves,
/// straight moves cost 1, diagonal moves cost sqrt(2) and need both orthogonal neighbours
/// passable (no corner cutting). sqrt(2) is taken as 1.414213562, the value the MovingAI .scen
/// files were computed with: printed with 8 decimals, the result matches their optimal_length.
/// Returns -1 when either cell is blocked or outside the map, or the goal cannot be reached.
/// Dijkstra, O(cells log cells).
double octileDistance(const GridMap& map, int sx, int sy, int gx, int gy);

/// A scenario of `agents` entries on `map`, written with `map_file_name` as each entry's map.
///
/// Starts are distinct, goals are distinct (one agent's start may be another's goal, as in
/// MovingAI), every start differs from its own goal and every goal is 4-connected to its start.
/// optimal_length is octileDistance(start, goal) and bucket = floor(optimal_length / 4).
/// The returned Scenario has an empty `file` and each entry's `line` set to its line in the
/// written file (2, 3, ...). Throws InputError when agents < 1 or when the map cannot hold that
/// many agents (the cells in 4-connected components of two or more cells).
Scenario generateScenario(const GridMap& map, const std::string& map_file_name, int agents,
                          std::uint64_t seed);

}  // namespace mrmp
