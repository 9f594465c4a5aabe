// `mrmp solve`: solve one instance and report the result.

#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/number_checks.hpp"
#include "cli/problem_options.hpp"
#include "cli/process_info.hpp"
#include "mrmp/analysis/advice.hpp"
#include "mrmp/envs/plan_formats.hpp"
#include "mrmp/envs/plan_io.hpp"
#include "mrmp/error.hpp"
#include "mrmp/solvers/solver_registry.hpp"
#include "mrmp/validate.hpp"

namespace mrmp::cli {
namespace {

// Set by SIGINT/SIGTERM; the termination condition of the setup and the search watches it.
std::atomic<bool> g_stop{false};

extern "C" void onSignal(int) { g_stop.store(true); }

struct SolveOptions {
  ProblemOptions problem;
  std::string solver = "cbs";
  std::vector<std::string> params;
  double time_limit = 60.0;
  std::uint64_t node_limit = 0;
  std::string plan_out;
  std::string paths_out;       // CBSH2-RTC/EECBS paths file
  std::string visualizer_out;  // mapf-visualizer result file
  std::string render;
  bool json = false;
  bool validate = true;
  std::string prefer = "complete";  // --solver auto: the flowchart's preference
  std::string model;                // --solver auto: a learned model instead of the flowchart
  CLI::Option* prefer_option = nullptr;
  CLI::Option* model_option = nullptr;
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

// What the mapf-visualizer file records about the run.
PlanFileContext visualizerContext(const SolveOptions& o, const Problem& problem,
                                  const SolveResult& result, const std::string& solver) {
  PlanFileContext c;
  c.map_file = o.problem.grid.map.empty() ? problem.name : o.problem.grid.map;
  c.solver = solver;
  c.comp_time_ms = result.stats.runtime_s * 1000.0;
  c.resolution = o.problem.grid.map.empty() ? 1 : o.problem.grid.resolution;
  return c;
}

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Ctrl-C and SIGTERM set g_stop while a solve runs (from before loading to the end of search).
class StopOnSignal {
 public:
  StopOnSignal() {
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
  }
  ~StopOnSignal() {
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
  }
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;
};

int run(const SolveOptions& o) {
  // -t bounds the whole command: the deadline starts before anything is loaded, and the setup
  // (roadmap, components, conflict tables) checks it as the search does.
  const Clock::time_point start = Clock::now();
  Termination termination;
  termination.setTimeLimit(o.time_limit);
  termination.setNodeLimit(o.node_limit);
  termination.setStopFlag(&g_stop);
  std::optional<StopOnSignal> signals;
  signals.emplace();
  // --solver auto picks CBS or CBSw/P once the problem is built (analysis/advice.hpp); its
  // parameters must suit both.
  const bool advised = o.solver == "auto";
  if (!advised && (o.prefer_option->count() > 0 || o.model_option->count() > 0)) {
    throw InputError(std::string(o.model_option->count() > 0 ? "--model" : "--prefer") +
                     " applies to --solver auto only");
  }
  std::unique_ptr<Solver> solver;
  std::optional<AdviceModel> model;
  if (advised) {
    for (const char* name : {"cbs", "cbswp"}) makeSolver(name, parseParams(o.params));
    if (!o.model.empty()) model = loadAdviceModel(o.model);
  } else {
    solver = makeSolver(o.solver, parseParams(o.params));
  }
  std::optional<Advice> advice;

  Problem problem;
  SolveResult result;
  std::string setup_step;  // the setup step that was stopped, if any
  try {
    problem = loadProblem(o.problem, &termination);
  } catch (const Interrupted& e) {
    setup_step = e.step();
    result.status =
        e.reason() == StopReason::Interrupted ? SolveStatus::Interrupted : SolveStatus::Timeout;
  }
  const bool loaded = problem.built();
  if (loaded && advised) {
    // The advice's topology analysis counts as setup.
    advice = adviseProblem(problem, parsePreference(o.prefer), model ? &*model : nullptr);
    solver = makeSolver(solverChoiceName(advice->choice), parseParams(o.params));
  }
  const double setup_s = secondsSince(start);
  if (loaded) {
    const SolveInput input{problem.instance, *problem.conflicts, termination, nullptr};
    result = solver->solve(input);
  }
  signals.reset();

  ValidationResult validation;
  if (result.solved() && o.validate) {
    ValidationOptions vo;
    vo.edge_check = problem.edge_check;
    validation = validateSolution(problem.instance, result.solution, *problem.geometry, vo);
  }
  if (result.solved() && !o.plan_out.empty()) {
    savePlan(problem.instance, result.solution, o.plan_out);
  }
  if (result.solved() && !o.paths_out.empty()) {
    savePathsPlan(problem.instance, result.solution, o.paths_out);
  }
  if (result.solved() && !o.visualizer_out.empty()) {
    saveVisualizerPlan(problem.instance, result.solution,
                       visualizerContext(o, problem, result, solver->name()), o.visualizer_out);
  }
  if (result.solved() && !o.render.empty()) {
    writePlanAnimation(problem, result.solution, o.render);
  }

  const bool grid = !o.problem.grid.map.empty();
  const double r = problem.cost_unit;
  const long long soc_steps = result.solved() ? sumOfCosts(result.solution) : 0;
  const Timestep span = result.solved() ? makespan(result.solution) : 0;
  const SolveStats& s = result.stats;
  const bool stopped = result.status == SolveStatus::Timeout ||
                       result.status == SolveStatus::Interrupted ||
                       result.status == SolveStatus::NodeLimit;
  if (o.json) {
    using nlohmann::json;
    auto known = [loaded](auto value) { return loaded ? json(value) : json(nullptr); };
    json j;
    j["solved"] = result.solved();
    j["status"] = toString(result.status);
    if (stopped) j["stopped_in"] = loaded ? "search" : "setup";
    if (!loaded) j["stopped_at"] = setup_step;
    j["soc"] = result.solved() ? json(double(soc_steps) / r) : json(nullptr);
    j["soc_steps"] = result.solved() ? json(soc_steps) : json(nullptr);
    j["makespan"] = result.solved() ? json(span) : json(nullptr);
    j["runtime_s"] = s.runtime_s;
    j["setup_s"] = setup_s;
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
    j["solver"] = solver ? solver->name() : o.solver;
    json params = json::object();
    if (solver) {
      for (const auto& [k, v] : solver->params()) params[k] = v;
    }
    j["params"] = params;
    if (advised) {
      j["auto_choice"] = advice ? json(solverChoiceName(advice->choice)) : json(nullptr);
      if (advice) {
        j["advice"] = {
            {"policy", advice->policy}, {"reason", advice->reason}, {"path", adviceLines(*advice)}};
      }
    }
    if (loaded) {
      j[grid ? "map" : "problem"] = problem.name;
    } else {
      j[grid ? "map" : "problem"] =
          std::filesystem::path(grid ? o.problem.grid.map : o.problem.problem).stem().string();
    }
    j["agents"] = loaded ? json(problem.instance.size())
                         : (grid ? json(o.problem.grid.agents) : json(nullptr));
    if (grid) j["resolution"] = o.problem.grid.resolution;
    j["vertices"] = known(problem.representation.vertices);
    j["build_time_s"] = known(buildSeconds(problem));
    j["edge_check"] = problem.edge_check == EdgeCheck::Swept ? "swept" : "midpoint";
    j["time_limit_s"] = o.time_limit;
    j["total_s"] = secondsSince(start);
    std::cout << j.dump() << "\n";
  } else {
    std::cout << "status       " << toString(result.status);
    if (!loaded) std::cout << " (during setup: " << setup_step << ")";
    std::cout << "\n";
    if (advice) {
      std::cout << "solver       " << solver->name() << " (auto, " << advice->policy << ": "
                << advice->reason << ")\n";
    }
    if (result.solved()) {
      std::cout << "soc          " << double(soc_steps) / r << (grid ? " cells (" : " (")
                << soc_steps << " timesteps)\n"
                << "makespan     " << span << " timesteps\n";
      if (o.validate) {
        std::cout << "valid        " << (validation.valid ? "yes" : "NO: " + validation.violation)
                  << "\n";
      }
    }
    std::cout << std::fixed << std::setprecision(4) << "setup        " << setup_s
              << " s (load, roadmap, conflict tables)\n"
              << "runtime      " << s.runtime_s << " s (low level " << s.low_level_s
              << " s, conflicts " << s.conflicts_s << " s)\n"
              << "high level   " << s.hl_expanded << " expanded, " << s.hl_generated
              << " generated\n"
              << "low level    " << s.ll_searches << " searches, " << s.ll_expanded << " expanded\n"
              << "peak memory  " << std::setprecision(1) << peakRssBytes() / 1048576.0 << " MiB\n"
              << "total        " << std::setprecision(4) << secondsSince(start) << " s\n";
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
  std::vector<std::string> choices = solverNames();
  choices.push_back("auto");
  sub->add_option(
         "-s,--solver", o->solver,
         "Solver: " + names + "|auto (CBS or CBSw/P, as mrmp recommend advises for the problem)")
      ->check(CLI::IsMember(choices))
      ->capture_default_str();
  o->prefer_option =
      sub->add_option("--prefer", o->prefer,
                      "--solver auto: what small problems in narrow spaces favour: complete (CBS) "
                      "or fast (CBSw/P)")
          ->check(CLI::IsMember({"complete", "fast"}))
          ->capture_default_str();
  o->model_option = sub->add_option("--model", o->model,
                                    "--solver auto: a learned model (mrmp recommend --learn) "
                                    "instead of the flowchart")
                        ->check(CLI::ExistingFile);
  sub->add_option("-p,--param", o->params, "Solver parameter KEY=VALUE (repeatable)");
  sub->add_option("-t,--time-limit", o->time_limit, "Seconds before giving up")
      ->check(positiveSeconds(1e7))
      ->capture_default_str();
  sub->add_option("--node-limit", o->node_limit, "High-level nodes before giving up (0: none)")
      ->check(nonNegativeInteger());
  sub->add_option("-o,--plan-out", o->plan_out, "Write the plan (JSON) here");
  sub->add_option("--output-paths", o->paths_out,
                  "Also write the plan as CBSH2-RTC/EECBS paths ('Agent i: (row,col)->...'); grid "
                  "maps only: cells at r = 1, lattice points (cell x r) at r > 1");
  sub->add_option("--output-visualizer", o->visualizer_out,
                  "Also write the plan as a mapf-visualizer result file ((x,y) per timestep); grid "
                  "maps only: cells at r = 1, lattice points (cell x r) at r > 1");
  sub->add_option("--render", o->render,
                  "Write the plan's animation here (HTML, as mrmp render --out writes it)");
  sub->add_flag("--json", o->json, "Print one JSON object");
  sub->add_flag("!--no-validate", o->validate, "Skip validating the solution");
  return {sub, [o] { return run(*o); }};
}

}  // namespace mrmp::cli
