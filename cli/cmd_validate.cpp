// `mrmp validate`: check a plan file against an instance, from the robots' geometry.

#include <iostream>

#include "cli/commands.hpp"
#include "cli/grid_options.hpp"
#include "envs/plan_io.hpp"
#include "mrmp/error.hpp"
#include "mrmp/validate.hpp"

namespace mrmp::cli {
namespace {

struct ValidateOptions {
  GridOptions grid;
  std::string plan;
};

int run(const ValidateOptions& o) {
  if (o.grid.map.empty() || o.grid.scen.empty() || o.grid.agents <= 0 || o.plan.empty()) {
    throw InputError("validate: --map, --scen, --agents and --plan are required");
  }
  GridProblem problem = loadGridProblem(o.grid.map, o.grid.scen, o.grid.agents, o.grid.settings());
  const Solution solution = loadPlan(problem.instance, o.plan);
  ValidationOptions vo;
  vo.edge_check = o.grid.settings().edge_check;
  const ValidationResult r = validateSolution(problem.instance, solution, *problem.geometry, vo);
  if (r.valid) {
    std::cout << "valid: " << solution.size() << " agents, sum of costs "
              << double(sumOfCosts(solution)) / o.grid.resolution << " cells\n";
    return kExitOk;
  }
  std::cout << "invalid: " << r.violation << "\n";
  return kExitNotOk;
}

}  // namespace

Command addValidateCommand(CLI::App& app) {
  auto o = std::make_shared<ValidateOptions>();
  CLI::App* sub = app.add_subcommand("validate", "Check a plan file against a MovingAI instance");
  addGridOptions(*sub, o->grid);
  sub->add_option("--plan", o->plan, "Plan file (JSON, as written by solve --plan-out)")
      ->check(CLI::ExistingFile);
  return {sub, [o] { return run(*o); }};
}

}  // namespace mrmp::cli
