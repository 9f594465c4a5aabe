// `mrmp validate`: check a plan file against an instance, from the robots' geometry.

#include <iostream>

#include "cli/commands.hpp"
#include "cli/problem_options.hpp"
#include "envs/plan_io.hpp"
#include "mrmp/error.hpp"
#include "mrmp/validate.hpp"

namespace mrmp::cli {
namespace {

struct ValidateOptions {
  ProblemOptions problem;
  std::string plan;
};

int run(const ValidateOptions& o) {
  if (o.plan.empty()) throw InputError("validate: --plan is required");
  const LoadedProblem problem = loadProblem(o.problem);
  const Solution solution = loadPlan(*problem.instance, o.plan);
  ValidationOptions vo;
  vo.edge_check = problem.edge_check;
  const ValidationResult r = validateSolution(*problem.instance, solution, *problem.geometry, vo);
  if (r.valid) {
    std::cout << "valid: " << solution.size() << " agents, sum of costs "
              << double(sumOfCosts(solution)) / problem.cost_unit
              << (problem.grid ? " cells\n" : "\n");
    return kExitOk;
  }
  std::cout << "invalid: " << r.violation << "\n";
  return kExitNotOk;
}

}  // namespace

Command addValidateCommand(CLI::App& app) {
  auto o = std::make_shared<ValidateOptions>();
  CLI::App* sub = app.add_subcommand(
      "validate", "Check a plan file against a MovingAI instance or a problem file");
  addProblemOptions(*sub, o->problem);
  sub->add_option("--plan", o->plan, "Plan file (JSON, as written by solve --plan-out)")
      ->check(CLI::ExistingFile);
  return {sub, [o] { return run(*o); }};
}

}  // namespace mrmp::cli
