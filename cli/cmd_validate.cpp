// `mrmp validate`: check a plan file against an instance, from the robots' geometry.

#include <iostream>
#include <optional>

#include "cli/commands.hpp"
#include "cli/problem_options.hpp"
#include "mrmp/envs/plan_formats.hpp"
#include "mrmp/error.hpp"
#include "mrmp/validate.hpp"

namespace mrmp::cli {
namespace {

struct ValidateOptions {
  ProblemOptions problem;
  std::string plan;
  std::string plan_format = "auto";
};

int run(const ValidateOptions& o) {
  if (o.plan.empty()) throw InputError("validate: --plan is required");
  const Problem problem = loadProblem(o.problem);
  PlanFileContext context;
  context.map_file = o.problem.grid.map;
  context.resolution = o.problem.grid.map.empty() ? 1 : o.problem.grid.resolution;
  const std::optional<PlanFormat> format =
      o.plan_format == "auto" ? std::nullopt : std::optional(parsePlanFormat(o.plan_format));
  const Solution solution = loadPlanFile(problem.instance, o.plan, format, context);
  ValidationOptions vo;
  vo.edge_check = problem.edge_check;
  const ValidationResult r = validateSolution(problem.instance, solution, *problem.geometry, vo);
  if (r.valid) {
    std::cout << "valid: " << solution.size() << " agents, sum of costs "
              << double(sumOfCosts(solution)) / problem.cost_unit
              << (problem.setting->grid ? " cells\n" : "\n");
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
  sub->add_option("--plan", o->plan,
                  "Plan file: JSON (solve -o), CBSH2-RTC/EECBS paths (solve --output-paths) or a "
                  "mapf-visualizer result (solve --output-visualizer)")
      ->check(CLI::ExistingFile);
  sub->add_option("--plan-format", o->plan_format,
                  "Format of --plan: auto (from its content), json, paths or visualizer; paths and "
                  "visualizer positions are cells at r = 1, lattice points (cell x r) at r > 1")
      ->check(CLI::IsMember({"auto", "json", "paths", "visualizer"}))
      ->capture_default_str();
  return {sub, [o] { return run(*o); }};
}

}  // namespace mrmp::cli
