#include "cli/problem_options.hpp"

#include <utility>

#include "mrmp/envs/problem_file.hpp"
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

Problem load(const ProblemOptions& o, const Termination* termination) {
  BuildOptions options;
  options.budget = BuildBudget::forVertices(o.grid.max_vertices);
  options.termination = termination;
  if (!o.problem.empty()) {
    checkProblemFileOptions(o.grid);
    ProblemSpec spec = parseProblemFile(o.problem);
    if (given(o.grid.edge_check_option)) spec.edge_check = parseEdgeCheck(o.grid.edge_check);
    return buildProblem(spec, options);
  }
  if (o.grid.map.empty() || o.grid.scen.empty() || o.grid.agents <= 0) {
    throw InputError("give --map, --scen and --agents (or --problem FILE)");
  }
  return loadMovingAiProblem(o.grid.map, o.grid.scen, o.grid.agents, o.grid.settings(),
                             termination);
}

}  // namespace

double buildSeconds(const Problem& problem) {
  return problem.representation.roadmap_s + problem.representation.conflict_table_s;
}

Problem loadProblem(const ProblemOptions& o, const Termination* termination) {
  try {
    return load(o, termination);
  } catch (const BudgetError& e) {
    throw InputError(budgetMessage(e));
  }
}

}  // namespace mrmp::cli
