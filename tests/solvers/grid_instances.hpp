#pragma once
// Small hand-written instances for solver tests: maps drawn as rows of text and MovingAI-style
// problems on them.

#include <algorithm>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "mrmp/envs/movingai.hpp"
#include "mrmp/envs/problem.hpp"
#include "mrmp/error.hpp"
#include "mrmp/grid_map.hpp"

namespace mrmp::testing {

/// Start and goal cells of one agent.
struct Cells {
  int sx, sy, gx, gy;
};

/// A map from rows of text, '@' blocked, anything else free; row 0 is y = 0.
inline GridMap parseRows(const std::vector<std::string>& rows) {
  GridMap m(int(rows[0].size()), int(rows.size()));
  for (int y = 0; y < m.height(); ++y) {
    for (int x = 0; x < m.width(); ++x) m.setBlocked(x, y, rows[y][x] == '@');
  }
  return m;
}

/// The problem of `agents` on `map` at resolution `r`, as a scenario file would give it.
inline Problem gridProblem(const GridMap& map, int r, const std::vector<Cells>& agents) {
  GridSettings settings;
  settings.resolution = r;
  auto setting = buildGridSetting(map, settings);
  Scenario scen;
  scen.file = "test.scen";
  for (const Cells& c : agents) {
    ScenarioEntry e;
    e.map_width = map.width();
    e.map_height = map.height();
    e.start_x = c.sx;
    e.start_y = c.sy;
    e.goal_x = c.gx;
    e.goal_y = c.gy;
    e.line = int(scen.entries.size()) + 2;
    scen.entries.push_back(e);
  }
  return buildGridProblem(setting, scen, int(agents.size()));
}

/// Random start and goal cells for `agents` agents on `map`, all 2 * agents of them distinct free
/// cells (a shuffle of the free cells drawn from `rng`); nothing, without drawing, when the map
/// has fewer free cells.
inline std::optional<std::vector<Cells>> randomStartsAndGoals(const GridMap& map, int agents,
                                                              std::mt19937_64& rng) {
  std::vector<std::pair<int, int>> free_cells;
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      if (map.passable(x, y)) free_cells.emplace_back(x, y);
    }
  }
  if (int(free_cells.size()) < 2 * agents) return std::nullopt;
  std::shuffle(free_cells.begin(), free_cells.end(), rng);
  std::vector<Cells> cells;
  for (int a = 0; a < agents; ++a) {
    const auto s = free_cells[a], g = free_cells[agents + a];
    cells.push_back({s.first, s.second, g.first, g.second});
  }
  return cells;
}

/// Calls f(problem, trial) for random tiny instances: 36 trials from `seed`, every third at r = 2
/// on a 3 x 3 map with one blocked cell and 2 agents, the others at r = 1 on a 5 x 4 map with
/// four and 3 agents; distinct free start cells, goals drawn from the same cells. Trials whose
/// problem is bad input (duplicate goals, an unreachable goal, an isolated cell) are skipped.
template <class F>
void forEachRandomTinyInstance(std::uint64_t seed, F&& f) {
  std::mt19937_64 rng(seed);
  for (int trial = 0; trial < 36; ++trial) {
    const int r = trial % 3 == 0 ? 2 : 1;
    const int w = r == 1 ? 5 : 3, h = r == 1 ? 4 : 3;
    const int agents = r == 1 ? 3 : 2;
    GridMap map(w, h);
    for (int k = 0; k < (r == 1 ? 4 : 1); ++k) map.setBlocked(int(rng() % w), int(rng() % h));
    std::vector<std::pair<int, int>> free_cells;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        if (map.passable(x, y)) free_cells.emplace_back(x, y);
      }
    }
    if (int(free_cells.size()) < agents + 1) continue;
    std::shuffle(free_cells.begin(), free_cells.end(), rng);
    std::vector<Cells> cells;
    for (int a = 0; a < agents; ++a) {
      const auto s = free_cells[a];
      const auto g = free_cells[(a + 1 + trial % 2) % free_cells.size()];
      cells.push_back({s.first, s.second, g.first, g.second});
    }
    Problem p;
    try {
      p = gridProblem(map, r, cells);
    } catch (const InputError&) {
      continue;
    }
    f(p, trial);
  }
}

}  // namespace mrmp::testing
