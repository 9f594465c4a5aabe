#include "cli/problem_options.hpp"

#include <chrono>
#include <set>
#include <utility>

#include "mrmp/error.hpp"

namespace mrmp::cli {

void addProblemOptions(CLI::App& app, ProblemOptions& o) {
  addGridOptions(app, o.grid);
  app.add_option("--problem", o.problem,
                 "Problem file (YAML: workspace, URDF robots, roadmap) instead of --map/--scen")
      ->check(CLI::ExistingFile);
}

namespace {

bool given(const CLI::Option* option) { return option != nullptr && option->count() > 0; }

// Options of MovingAI instances that a problem file decides itself: an error, not ignored.
void checkProblemFileOptions(const GridOptions& g) {
  const std::pair<const CLI::Option*, const char*> rules[] = {
      {g.map_option, "--map does not apply to --problem (the problem file names its workspace)"},
      {g.scen_option, "--scen does not apply to --problem (the problem file lists its robots)"},
      {g.agents_option, "--agents does not apply to --problem (the problem file lists its robots)"},
      {g.resolution_option,
       "--resolution does not apply to --problem (the problem file sets its roadmap)"},
      {g.footprint_option,
       "--footprint does not apply to --problem (the problem file's URDF robots have their own "
       "shapes)"},
  };
  for (const auto& [option, message] : rules) {
    if (given(option)) throw InputError(message);
  }
}

LoadedProblem load(const ProblemOptions& o, const Termination* termination) {
  LoadedProblem p;
  if (!o.problem.empty()) {
    checkProblemFileOptions(o.grid);
    ProblemFileOptions options;
    if (given(o.grid.edge_check_option)) options.edge_check = parseEdgeCheck(o.grid.edge_check);
    options.budget = BuildBudget::forVertices(o.grid.max_vertices);
    options.termination = termination;
    p.robots = std::make_shared<RobotProblem>(loadProblemFile(o.problem, options));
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

}  // namespace

LoadedProblem loadProblem(const ProblemOptions& o, const Termination* termination) {
  try {
    return load(o, termination);
  } catch (const BudgetError& e) {
    throw InputError(budgetMessage(e));
  }
}

}  // namespace mrmp::cli
