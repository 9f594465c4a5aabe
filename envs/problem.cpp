#include "mrmp/envs/problem.hpp"

#include <chrono>

#include "mrmp/envs/fcl_geometric_model.hpp"
#include "mrmp/envs/lattice_conflict_checker.hpp"
#include "mrmp/envs/problem_build_detail.hpp"
#include "mrmp/envs/problem_file.hpp"
#include "mrmp/envs/roadmap_conflict_checker.hpp"
#include "mrmp/error.hpp"

namespace mrmp {
namespace {

using Clock = std::chrono::steady_clock;
using detail::robotError;

std::string cellText(const std::vector<double>& c) {
  return "(" + std::to_string(int(c[0])) + ", " + std::to_string(int(c[1])) + ")";
}

// An agent on a grid roadmap: its cells' centres, reachable from each other.
Agent gridAgent(const ProblemSetting& s, const AgentSpec& spec, std::size_t i) {
  const RobotType& t = s.types.front();
  Agent a;
  a.roadmap = t.roadmap;
  a.name = spec.name;
  a.start = s.grid->cellVertex(int(spec.start[0]), int(spec.start[1]));
  a.goal = s.grid->cellVertex(int(spec.goal[0]), int(spec.goal[1]));
  const std::string who = spec.name.empty() ? "agent " + std::to_string(i) : spec.name;
  if (a.start == kNoVertex) {
    throw ParseError(
        spec.source, spec.line,
        who + ": start " + cellText(spec.start) + " is not on the roadmap (isolated cell)");
  }
  if (a.goal == kNoVertex) {
    throw ParseError(
        spec.source, spec.line,
        who + ": goal " + cellText(spec.goal) + " is not on the roadmap (isolated cell)");
  }
  if (t.component[a.start] != t.component[a.goal]) {
    throw ParseError(spec.source, spec.line, who + ": goal is unreachable from the start");
  }
  return a;
}

// The vertices of a start and goal the PRM of `t` was built with.
std::pair<VertexId, VertexId> placedPair(const RobotType& t, const AgentSpec& spec) {
  for (std::size_t j = 0; j + 1 < t.placed.size(); j += 2) {
    if (t.placed[j] == spec.start && t.placed[j + 1] == spec.goal) {
      return {VertexId(j), VertexId(j + 1)};
    }
  }
  robotError(spec, "start and goal are not vertices of the roadmap (build the setting with them)");
}

// An agent on a prm, prmstar or lattice roadmap, its goal connected to its start.
Agent robotAgent(const ProblemSetting& s, const RobotType& t, const AgentSpec& spec) {
  Agent a;
  a.roadmap = t.roadmap;
  a.name = spec.name;
  if (s.spec.roadmap.kind == RoadmapKind::Lattice) {
    a.start = detail::latticeVertexOf(s, *t.roadmap, spec.start);
    a.goal = detail::latticeVertexOf(s, *t.roadmap, spec.goal);
    if (a.start == kNoVertex) robotError(spec, "start is not a vertex of the lattice");
    if (a.goal == kNoVertex) robotError(spec, "goal is not a vertex of the lattice");
  } else {
    std::tie(a.start, a.goal) = placedPair(t, spec);
  }
  if (t.component[a.start] != t.component[a.goal]) {
    robotError(spec,
               "the roadmap does not connect its start to its goal (try more vertices, a larger k "
               "or a finer lattice)");
  }
  return a;
}

// A conflict checker built elsewhere and shared (BuildOptions::conflicts).
class SharedConflictChecker : public ConflictChecker {
 public:
  explicit SharedConflictChecker(std::shared_ptr<const ConflictChecker> tables)
      : tables_(std::move(tables)) {}
  std::optional<Conflict> firstConflict(const Solution& solution) const override {
    return tables_->firstConflict(solution);
  }
  void conflictsWith(const Solution& solution, AgentId a, const Path& path_a,
                     std::vector<Conflict>& out) const override {
    tables_->conflictsWith(solution, a, path_a, out);
  }
  bool pathsConflict(AgentId a, const Path& pa, AgentId b, const Path& pb) const override {
    return tables_->pathsConflict(a, pa, b, pb);
  }
  void conflictingStates(AgentId self, const Place& place, AgentId other,
                         std::vector<Place>& out) const override {
    tables_->conflictingStates(self, place, other, out);
  }
  void conflictingMotions(AgentId self, const Place& motion, AgentId other,
                          std::vector<Place>& out) const override {
    tables_->conflictingMotions(self, motion, other, out);
  }
  std::uint32_t robotType(AgentId a) const override { return tables_->robotType(a); }

 private:
  std::shared_ptr<const ConflictChecker> tables_;
};

std::unique_ptr<ConflictChecker> conflictChecker(const Problem& p, const BuildOptions& options) {
  const ProblemSetting& s = *p.setting;
  if (options.conflicts) return std::make_unique<SharedConflictChecker>(options.conflicts);
  if (s.spec.roadmap.kind == RoadmapKind::Grid) {
    return std::make_unique<LatticeConflictChecker>(p.instance, p.bodies, p.edge_check,
                                                    options.termination);
  }
  try {
    return std::make_unique<RoadmapConflictChecker>(p.instance, p.bodies, p.edge_check,
                                                    options.termination, options.budget);
  } catch (const BudgetError& e) {
    throw BudgetError(s.spec.source.empty() ? std::string(e.what())
                                            : s.spec.source + ": " + e.what());
  }
}

// Robots that collide at their starts, or at their goals, make the problem unsolvable.
void checkEnds(const Problem& p) {
  for (int end = 0; end < 2; ++end) {
    Solution still;
    for (const Agent& a : p.instance.agents) still.push_back({{end ? a.goal : a.start, 0}});
    if (const auto c = p.conflicts->firstConflict(still)) {
      const std::string& source = p.setting->spec.source;
      throw InputError((source.empty() ? "" : source + ": ") + "robots " +
                       p.instance.agents[c->a].name + " and " + p.instance.agents[c->b].name +
                       " collide at their " + (end ? "goals" : "starts"));
    }
  }
}

}  // namespace

Problem buildProblem(std::shared_ptr<const ProblemSetting> setting,
                     const std::vector<AgentSpec>& agents, const BuildOptions& options) {
  const ProblemSetting& s = *setting;
  const bool grid = s.spec.roadmap.kind == RoadmapKind::Grid;
  Problem p;
  p.name = s.spec.name;
  p.agents = agents;
  for (std::size_t i = 0; i < agents.size(); ++i) {
    const int type = s.typeOf(agents[i].robot);
    if (type < 0) {
      throw InputError(detail::agentWhere(agents[i]) + "robot " + agents[i].name +
                       ": its model is not a robot type of the setting");
    }
    const RobotType& t = s.types[std::size_t(type)];
    p.instance.agents.push_back(grid ? gridAgent(s, agents[i], i) : robotAgent(s, t, agents[i]));
    p.bodies.push_back(t.body);
  }
  checkInstance(p.instance);
  p.edge_check = s.spec.edge_check;
  p.tolerances = s.spec.tolerances;
  p.cost_unit = s.cost_unit;
  p.representation = s.representation;
  p.setting = std::move(setting);
  const auto t0 = Clock::now();
  p.conflicts = conflictChecker(p, options);
  if (!options.conflicts) {
    p.representation.conflict_table_s = std::chrono::duration<double>(Clock::now() - t0).count();
  }
  p.geometry = std::make_unique<FclGeometricModel>(p.setting->workspace, p.bodies);
  if (!grid) checkEnds(p);
  return p;
}

Problem buildProblem(const ProblemSpec& spec, const BuildOptions& options) {
  return buildProblem(buildSetting(spec, options), spec.agents, options);
}

Problem loadProblemFile(const std::string& problem_file, const BuildOptions& options) {
  return buildProblem(parseProblemFile(problem_file), options);
}

std::vector<AgentSpec> movingAiAgents(const Scenario& scenario, const GridMap& map, int agents,
                                      double footprint) {
  std::vector<AgentSpec> out;
  for (const ScenarioEntry& e : scenarioAgents(scenario, map, agents)) {
    AgentSpec a;
    a.robot.footprint = footprint;
    a.start = {double(e.start_x), double(e.start_y)};
    a.goal = {double(e.goal_x), double(e.goal_y)};
    a.source = scenario.file;
    a.line = e.line;
    out.push_back(std::move(a));
  }
  return out;
}

ProblemSpec movingAiSpec(std::shared_ptr<const GridMap> map, const std::string& map_file,
                         const Scenario& scenario, int agents, const GridSettings& settings) {
  ProblemSpec spec;
  spec.name = map->name();
  spec.roadmap.kind = RoadmapKind::Grid;
  spec.roadmap.resolution = settings.resolution;
  spec.roadmap.footprint = settings.footprint;
  spec.edge_check = settings.edge_check;
  spec.tolerances = settings.tolerances;
  if (agents > 0) spec.agents = movingAiAgents(scenario, *map, agents, settings.footprint);
  spec.workspace.map_file = map_file;
  spec.workspace.map = std::move(map);
  return spec;
}

ProblemSpec movingAiSpec(const std::string& map_file, const std::string& scen_file, int agents,
                         const GridSettings& settings) {
  auto map = std::make_shared<const GridMap>(loadMovingAiMap(map_file));
  const Scenario scen = loadMovingAiScenario(scen_file);
  return movingAiSpec(std::move(map), map_file, scen, agents, settings);
}

std::shared_ptr<const ProblemSetting> buildGridSetting(GridMap map, const GridSettings& settings,
                                                       const Termination* termination) {
  BuildOptions options;
  options.budget = settings.budget;
  options.termination = termination;
  auto shared = std::make_shared<const GridMap>(std::move(map));
  return buildSetting(movingAiSpec(std::move(shared), "", Scenario{}, 0, settings), options);
}

Problem buildGridProblem(std::shared_ptr<const ProblemSetting> setting, const Scenario& scenario,
                         int agents, const Termination* termination) {
  if (!setting->map) throw InputError("buildGridProblem: not a grid setting");
  const auto team =
      movingAiAgents(scenario, *setting->map, agents, setting->spec.roadmap.footprint);
  BuildOptions options;
  options.termination = termination;
  return buildProblem(std::move(setting), team, options);
}

Problem loadMovingAiProblem(const std::string& map_file, const std::string& scen_file, int agents,
                            const GridSettings& settings, const Termination* termination) {
  BuildOptions options;
  options.budget = settings.budget;
  options.termination = termination;
  return buildProblem(movingAiSpec(map_file, scen_file, agents, settings), options);
}

}  // namespace mrmp
