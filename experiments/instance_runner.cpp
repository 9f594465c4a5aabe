#include "mrmp/experiments/instance_runner.hpp"

#include <csignal>
#include <cstring>

#include "mrmp/error.hpp"
#include "mrmp/experiments/csv_table.hpp"
#include "mrmp/solvers/solver_registry.hpp"
#include "mrmp/validate.hpp"

namespace mrmp {

ResultRow instanceRow(const InstanceTask& task, const std::string& status) {
  const Series& s = *task.series;
  ResultRow row;
  row.map_name = s.map_name;
  row.resolution = s.resolution;
  row.scenario = s.scenario;
  row.algorithm = s.solver;
  row.agents = task.agents;
  row.status = status;
  row.params = s.params_text;
  if (!task.chosen.empty()) {
    row.params += (row.params.empty() ? "" : ";") + autoChoiceParam(task.chosen);
  }
  row.seed = s.seed;
  row.time_limit = task.time_limit_s;
  row.edge_check = task.edge_check == EdgeCheck::Swept ? "swept" : "midpoint";
  return row;
}

InstanceOutcome runInstance(const InstanceTask& task, std::shared_ptr<const ProblemSetting> setting,
                            const Scenario& scenario, DistanceCache* distances) {
  InstanceOutcome out;
  // As for `mrmp solve`, the limit covers the instance's own setup (its conflict checker) and
  // the search; the shared setting and distance tables were built once, before.
  Termination termination;
  termination.setTimeLimit(task.time_limit_s);
  termination.setStopFlag(task.stop);
  Problem problem;
  std::unique_ptr<Solver> solver;
  try {
    if (task.series->solver == kAutoSolver && task.chosen.empty()) {
      throw InputError("auto: no solver chosen for the instance");
    }
    solver = task.chosen.empty() ? makeSolver(task.series->solver, task.series->params)
                                 : makeSolver(task.chosen, {});
    const auto agents =
        movingAiAgents(scenario, *setting->map, task.agents, setting->spec.roadmap.footprint);
    BuildOptions options;
    options.termination = &termination;
    problem = buildProblem(std::move(setting), agents, options);
  } catch (const InputError& e) {
    out.row = instanceRow(task, row_status::kError);
    out.message = e.what();
    return out;
  } catch (const Interrupted& e) {
    out.row =
        instanceRow(task, toString(e.reason() == StopReason::Interrupted ? SolveStatus::Interrupted
                                                                         : SolveStatus::Timeout));
    out.message = std::string("stopped during setup: ") + e.what();
    return out;
  }
  const SolveInput input{problem.instance, *problem.conflicts, termination, distances};
  const SolveResult result = solver->solve(input);

  out.row = instanceRow(task, toString(result.status));
  ResultRow& row = out.row;
  const SolveStats& s = result.stats;
  row.time_s = s.runtime_s;
  row.evaluated_nodes = s.hl_expanded;
  row.total_nodes = s.hl_generated;
  row.ll_searches = s.ll_searches;
  row.ll_expanded = s.ll_expanded;
  row.ll_generated = s.ll_generated;
  row.low_level_s = s.low_level_s;
  row.conflicts_s = s.conflicts_s;
  if (result.solved()) {
    row.soc_steps = sumOfCosts(result.solution);
    row.cost = double(*row.soc_steps) / double(task.series->resolution);
    row.makespan = makespan(result.solution);
    ValidationOptions options;
    options.edge_check = task.edge_check;
    const ValidationResult v =
        validateSolution(problem.instance, result.solution, *problem.geometry, options);
    row.valid = v.valid;
    if (!v.valid) out.message = "invalid solution: " + v.violation;
  }
  return out;
}

std::string encodeOutcome(const InstanceOutcome& outcome) {
  std::string message = outcome.message;
  for (char& c : message) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return csvLine(toFields(outcome.row)) + message + "\n";
}

InstanceOutcome decodeOutcome(const std::string& text) {
  const std::size_t end = text.find('\n');
  if (end == std::string::npos) throw InputError("incomplete result from the instance process");
  InstanceOutcome out;
  out.row = rowFromFields(splitCsvLine(text.substr(0, end)));
  const std::size_t end2 = text.find('\n', end + 1);
  if (end2 != std::string::npos) out.message = text.substr(end + 1, end2 - end - 1);
  return out;
}

InstanceOutcome childOutcome(const InstanceTask& task, const ChildExit& e) {
  InstanceOutcome out;
  if (e.killed) {
    out = {instanceRow(task, row_status::kKilled),
           "killed after " + std::to_string(int(e.wall_s)) + " s"};
  } else if (e.exited && e.code == 0) {
    try {
      out = decodeOutcome(e.output);
    } catch (const InputError& err) {
      out = {instanceRow(task, row_status::kCrash), err.what()};
    }
  } else if (e.signal == SIGKILL) {
    out = {instanceRow(task, row_status::kOutOfMemory), "killed by SIGKILL (out of memory?)"};
  } else if (e.signal != 0) {
    out = {instanceRow(task, row_status::kCrash), std::string("died of signal ") +
                                                      std::to_string(e.signal) + " (" +
                                                      ::strsignal(e.signal) + ")"};
  } else {
    out = {instanceRow(task, row_status::kCrash), "exited with code " + std::to_string(e.code)};
  }
  const std::string& status = out.row.status;
  if (status == row_status::kKilled || status == row_status::kCrash ||
      (status == row_status::kOutOfMemory && out.row.time_s == 0.0)) {
    out.row.time_s = e.wall_s;
  }
  out.row.peak_rss_mb = e.peak_rss_mb;
  return out;
}

}  // namespace mrmp
