#include "envs/grid_problem.hpp"

#include "mrmp/error.hpp"

namespace mrmp {

GridSetting::GridSetting(GridMap map, const GridSettings& settings, const Termination* termination)
    : map_(std::move(map)), settings_(settings) {
  HybridGridParams params;
  params.resolution = settings.resolution;
  params.footprint = settings.footprint;
  params.budget = settings.budget;
  params.termination = termination;
  grid_ = buildHybridGridRoadmap(map_, params);
  robot_ =
      std::make_shared<const RobotBody>(RobotBody::square(settings.footprint, settings.tolerances));
  workspace_ = gridWorkspace(map_);

  component_ = connectedComponents(*grid_.roadmap, termination);
}

GridProblem makeGridProblem(std::shared_ptr<const GridSetting> setting, const Scenario& scenario,
                            int agents, const Termination* termination) {
  GridProblem p;
  p.entries = scenarioAgents(scenario, setting->map(), agents);
  const HybridGridRoadmap& grid = setting->grid();
  std::vector<std::shared_ptr<const RobotBody>> bodies;
  for (std::size_t i = 0; i < p.entries.size(); ++i) {
    const ScenarioEntry& e = p.entries[i];
    Agent a;
    a.roadmap = grid.roadmap;
    a.start = grid.cellVertex(e.start_x, e.start_y);
    a.goal = grid.cellVertex(e.goal_x, e.goal_y);
    const std::string who = "agent " + std::to_string(i);
    if (a.start == kNoVertex) {
      throw ParseError(scenario.file, e.line,
                       who + ": start (" + std::to_string(e.start_x) + ", " +
                           std::to_string(e.start_y) + ") is not on the roadmap (isolated cell)");
    }
    if (a.goal == kNoVertex) {
      throw ParseError(scenario.file, e.line,
                       who + ": goal (" + std::to_string(e.goal_x) + ", " +
                           std::to_string(e.goal_y) + ") is not on the roadmap (isolated cell)");
    }
    if (setting->component(a.start) != setting->component(a.goal)) {
      throw ParseError(scenario.file, e.line, who + ": goal is unreachable from the start");
    }
    p.instance.agents.push_back(std::move(a));
    bodies.push_back(setting->robot());
  }
  checkInstance(p.instance);
  p.conflicts = std::make_unique<LatticeConflictChecker>(
      p.instance, bodies, setting->settings().edge_check, termination);
  p.geometry = std::make_unique<FclGeometricModel>(setting->workspace(), bodies);
  p.setting = std::move(setting);
  return p;
}

GridProblem loadGridProblem(const std::string& map_file, const std::string& scen_file, int agents,
                            const GridSettings& settings, const Termination* termination) {
  GridMap map = loadMovingAiMap(map_file);
  const Scenario scen = loadMovingAiScenario(scen_file);
  std::shared_ptr<const GridSetting> setting;
  try {
    setting = std::make_shared<const GridSetting>(std::move(map), settings, termination);
  } catch (const BudgetError& e) {
    throw BudgetError(map_file + ": " + e.what());
  }
  return makeGridProblem(std::move(setting), scen, agents, termination);
}

}  // namespace mrmp
