#include "cli/problem_options.hpp"

#include <chrono>
#include <set>

#include "mrmp/error.hpp"

namespace mrmp::cli {

void addProblemOptions(CLI::App& app, ProblemOptions& o) {
  addGridOptions(app, o.grid);
  app.add_option("--problem", o.problem,
                 "Problem file (YAML: workspace, URDF robots, roadmap) instead of --map/--scen")
      ->check(CLI::ExistingFile);
  app.callback([&app, &o] { o.edge_check_given = app.count("--edge-check") > 0; });
}

LoadedProblem loadProblem(const ProblemOptions& o, const Termination* termination) {
  LoadedProblem p;
  const bool grid = !o.grid.map.empty() || !o.grid.scen.empty() || o.grid.agents > 0;
  if (!o.problem.empty()) {
    if (grid) throw InputError("give either --problem or --map/--scen/--agents, not both");
    std::optional<EdgeCheck> check;
    if (o.edge_check_given) check = parseEdgeCheck(o.grid.edge_check);
    p.robots = std::make_shared<RobotProblem>(loadProblemFile(o.problem, check, termination));
    p.name = p.robots->name;
    p.instance = &p.robots->instance;
    p.conflicts = p.robots->conflicts.get();
    p.geometry = p.robots->geometry.get();
    p.edge_check = p.robots->edge_check;
    std::set<const Roadmap*> seen;
    for (const Agent& a : p.instance->agents) {
      if (seen.insert(a.roadmap.get()).second) p.vertices += a.roadmap->numVertices();
    }
    p.build_seconds = p.robots->build_seconds;
    return p;
  }
  if (o.grid.map.empty() || o.grid.scen.empty() || o.grid.agents <= 0) {
    throw InputError("give --map, --scen and --agents (or --problem FILE)");
  }
  const auto t0 = std::chrono::steady_clock::now();
  p.grid = std::make_shared<GridProblem>(
      loadGridProblem(o.grid.map, o.grid.scen, o.grid.agents, o.grid.settings(), termination));
  p.build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  p.name = p.grid->setting->map().name();
  p.instance = &p.grid->instance;
  p.conflicts = p.grid->conflicts.get();
  p.geometry = p.grid->geometry.get();
  p.edge_check = o.grid.settings().edge_check;
  p.cost_unit = o.grid.resolution;
  p.resolution = o.grid.resolution;
  p.vertices = p.grid->setting->roadmap()->numVertices();
  return p;
}

}  // namespace mrmp::cli
