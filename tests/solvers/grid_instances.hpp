#pragma once
// Small hand-written instances for solver tests: maps drawn as rows of text and MovingAI-style
// problems on them.

#include <string>
#include <vector>

#include "mrmp/envs/movingai.hpp"
#include "mrmp/envs/problem.hpp"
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

}  // namespace mrmp::testing
