// `mrmp solve`: solve one instance and report the result.

#include <atomic>
#include <csignal>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/number_checks.hpp"
#include "cli/problem_options.hpp"
#include "cli/process_info.hpp"
#include "envs/plan_io.hpp"
#include "mrmp/error.hpp"
#include "mrmp/validate.hpp"
#include "solvers/solver_registry.hpp"

namespace mrmp::cli {
namespace {

// Set by SIGINT/SIGTERM; the solver's termination condition watches it.
std::atomic<bool> g_stop{false};

extern "C" void onSignal(int) { g_stop.store(true); }

struct SolveOptions {
  ProblemOptions problem;
  std::string solver = "cbs";
  std::vector<std::string> params;
  double time_limit = 60.0;
  std::uint64_t node_limit = 0;
  std::string plan_out;
  bool json = false;
  bool validate = true;
};

ParamList parseParams(const std::vector<std::string>& items) {
  ParamList out;
  for (const auto& s : items) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw InputError("--param expects KEY=VALUE, got '" + s + "'");
    }
    out.emplace_back(s.substr(0, eq), s.substr(eq + 1));
  }
  return out;
}

int run(const SolveOptions& o) {
  auto solver = makeSolver(o.solver, parseParams(o.params));
  const LoadedProblem problem = loadProblem(o.problem);

  Termination termination;
  termination.setTimeLimit(o.time_limit);
  termination.setNodeLimit(o.node_limit);
  termination.setStopFlag(&g_stop);
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  const SolveInput input{*problem.instance, *problem.conflicts, termination, nullptr};
  const SolveResult result = solver->solve(input);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);

  ValidationResult validation;
  if (result.solved() && o.validate) {
    ValidationOptions vo;
    vo.edge_check = problem.edge_check;
    validation = validateSolution(*problem.instance, result.solution, *problem.geometry, vo);
  }
  if (result.solved() && !o.plan_out.empty()) {
    savePlan(*problem.instance, result.solution, o.plan_out);
  }

  const double r = problem.cost_unit;
  const long long soc_steps = result.solved() ? sumOfCosts(result.solution) : 0;
  const Timestep span = result.solved() ? makespan(result.solution) : 0;
  const SolveStats& s = result.stats;
  if (o.json) {
    nlohmann::json j;
    j["solved"] = result.solved();
    j["status"] = toString(result.status);
    j["soc"] = result.solved() ? nlohmann::json(double(soc_steps) / r) : nlohmann::json(nullptr);
    j["soc_steps"] = result.solved() ? nlohmann::json(soc_steps) : nlohmann::json(nullptr);
    j["makespan"] = result.solved() ? nlohmann::json(span) : nlohmann::json(nullptr);
    j["runtime_s"] = s.runtime_s;
    j["hl_expanded"] = s.hl_expanded;
    j["hl_generated"] = s.hl_generated;
    j["ll_searches"] = s.ll_searches;
    j["ll_expanded"] = s.ll_expanded;
    j["ll_generated"] = s.ll_generated;
    j["low_level_s"] = s.low_level_s;
    j["conflicts_s"] = s.conflicts_s;
    j["peak_rss_bytes"] = peakRssBytes();
    if (result.solved() && o.validate) j["valid"] = validation.valid;
    if (!validation.valid) j["violation"] = validation.violation;
    j["solver"] = solver->name();
    nlohmann::json params = nlohmann::json::object();
    for (const auto& [k, v] : solver->params()) params[k] = v;
    j["params"] = params;
    j[problem.grid ? "map" : "problem"] = problem.name;
    j["agents"] = problem.instance->size();
    if (problem.grid) j["resolution"] = problem.resolution;
    j["vertices"] = problem.vertices;
    j["build_time_s"] = problem.build_seconds;
    j["edge_check"] = problem.edge_check == EdgeCheck::Swept ? "swept" : "midpoint";
    j["time_limit_s"] = o.time_limit;
    std::cout << j.dump() << "\n";
  } else {
    std::cout << "status       " << toString(result.status) << "\n";
    if (result.solved()) {
      std::cout << "soc          " << double(soc_steps) / r << (problem.grid ? " cells (" : " (")
                << soc_steps << " timesteps)\n"
                << "makespan     " << span << " timesteps\n";
      if (o.validate) {
        std::cout << "valid        " << (validation.valid ? "yes" : "NO: " + validation.violation)
                  << "\n";
      }
    }
    std::cout << "runtime      " << std::fixed << std::setprecision(4) << s.runtime_s
              << " s (low level " << s.low_level_s << " s, conflicts " << s.conflicts_s << " s)\n"
              << "high level   " << s.hl_expanded << " expanded, " << s.hl_generated
              << " generated\n"
              << "low level    " << s.ll_searches << " searches, " << s.ll_expanded << " expanded\n"
              << "peak memory  " << std::setprecision(1) << peakRssBytes() / 1048576.0 << " MiB\n";
  }
  if (!validation.valid) return kExitNotOk;
  return result.solved() ? kExitOk : kExitNotOk;
}

}  // namespace

Command addSolveCommand(CLI::App& app) {
  auto o = std::make_shared<SolveOptions>();
  CLI::App* sub = app.add_subcommand(
      "solve", "Solve a MovingAI instance (hybrid grid roadmap) or a problem file");
  addProblemOptions(*sub, o->problem);
  std::string names;
  for (const auto& n : solverNames()) names += (names.empty() ? "" : "|") + n;
  sub->add_option("-s,--solver", o->solver, "Solver: " + names)
      ->check(CLI::IsMember(solverNames()))
      ->capture_default_str();
  sub->add_option("-p,--param", o->params, "Solver parameter KEY=VALUE (repeatable)");
  sub->add_option("-t,--time-limit", o->time_limit, "Seconds before giving up")
      ->check(positiveSeconds(1e7))
      ->capture_default_str();
  sub->add_option("--node-limit", o->node_limit, "High-level nodes before giving up (0: none)")
      ->check(nonNegativeInteger());
  sub->add_option("-o,--plan-out", o->plan_out, "Write the plan (JSON) here");
  sub->add_flag("--json", o->json, "Print one JSON object");
  sub->add_flag("!--no-validate", o->validate, "Skip validating the solution");
  return {sub, [o] { return run(*o); }};
}

}  // namespace mrmp::cli
