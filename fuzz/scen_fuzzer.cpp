// Fuzz target: MovingAI .scen files (loadMovingAiScenario), then every agent of a parsed file
// checked against a small map (scenarioAgents) and built into a grid problem (buildGridProblem).

#include <cmath>
#include <cstdint>
#include <memory>
#include <set>
#include <string>
#include <utility>

#include "mrmp/envs/movingai.hpp"
#include "mrmp/envs/problem.hpp"
#include "fuzz_support.hpp"

namespace {

/// The map the scenarios are checked against: tests/corpus/scen/map/room-8x8.map.
const std::shared_ptr<const mrmp::ProblemSetting>& setting() {
  static const auto s = mrmp::buildGridSetting(
      mrmp::loadMovingAiMap(MRMP_SOURCE_DIR "/tests/corpus/scen/map/room-8x8.map"),
      mrmp::GridSettings{});
  return s;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mrmp;
  const GridMap& map = *setting()->map;
  const std::string path = fuzz::writeInput("input.scen", data, size);
  Scenario scen;
  if (!fuzz::loads([&] { scen = loadMovingAiScenario(path); }, path)) return 0;

  int last_line = 1;
  for (const ScenarioEntry& e : scen.entries) {
    fuzz::check(e.line > last_line, "entries in file order, after the version line");
    last_line = e.line;
    fuzz::check(e.bucket >= 0 && e.start_x >= 0 && e.start_y >= 0 && e.goal_x >= 0 && e.goal_y >= 0,
                "no negative numbers");
    fuzz::check(e.map_width > 0 && e.map_height > 0, "a map of positive size");
    fuzz::check(std::isfinite(e.optimal_length) && e.optimal_length >= 0,
                "a finite, non-negative optimal length");
    fuzz::check(!e.map.empty(), "a map name");
  }
  if (scen.entries.empty()) return 0;

  const int agents = int(std::min<std::size_t>(scen.entries.size(), 64));
  std::vector<ScenarioEntry> picked;
  if (!fuzz::loads([&] { picked = scenarioAgents(scen, map, agents); }, path)) return 0;
  fuzz::check(picked.size() == std::size_t(agents), "one entry per agent");
  std::set<std::pair<int, int>> starts, goals;
  for (const ScenarioEntry& e : picked) {
    fuzz::check(e.map_width == map.width() && e.map_height == map.height(), "the map's size");
    fuzz::check(map.passable(e.start_x, e.start_y) && map.passable(e.goal_x, e.goal_y),
                "starts and goals on passable cells");
    fuzz::check(starts.emplace(e.start_x, e.start_y).second, "distinct starts");
    fuzz::check(goals.emplace(e.goal_x, e.goal_y).second, "distinct goals");
  }

  Problem problem;
  if (!fuzz::loads([&] { problem = buildGridProblem(setting(), scen, agents); }, path)) return 0;
  fuzz::check(problem.instance.size() == std::size_t(agents), "one agent per entry");
  for (const Agent& a : problem.instance.agents) {
    fuzz::check(a.start < a.roadmap->numVertices() && a.goal < a.roadmap->numVertices(),
                "starts and goals are roadmap vertices");
  }
  return 0;
}
