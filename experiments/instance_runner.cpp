#include "mrmp/experiments/instance_runner.hpp"

#include <chrono>
#include <csignal>
#include <cstring>

#include "mrmp/envs/roadmap_conflict_checker.hpp"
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
  row.roadmap = s.roadmap.kindName();
  row.roadmap_params = s.roadmap.paramsText();
  return row;
}

void recordRepresentation(ResultRow& row, const Representation& r) {
  row.roadmap_vertices = r.vertices;
  row.roadmap_edges = r.edges;
  row.roadmap_s = r.roadmap_s;
}

namespace {

/// Solves `problem` and fills in the row's statistics, cost and validity.
InstanceOutcome solveProblem(const InstanceTask& task, const Problem& problem, Solver& solver,
                             const Termination& termination, DistanceCache* distances,
                             InstanceOutcome out) {
  const SolveInput input{problem.instance, *problem.conflicts, termination, distances};
  const SolveResult result = solver.solve(input);
  ResultRow& row = out.row;
  row.status = toString(result.status);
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
    row.cost = double(*row.soc_steps) / problem.cost_unit;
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

}  // namespace

SharedProblem buildSharedProblem(const ProblemSpec& spec, const Termination* termination) {
  BuildOptions options;
  options.termination = termination;
  SharedProblem out;
  out.setting = buildSetting(spec, options);
  const ProblemSetting& s = *out.setting;
  Instance team;
  std::vector<std::shared_ptr<const RobotBody>> bodies;
  for (const AgentSpec& a : spec.agents) {
    const int type = s.typeOf(a.robot);
    if (type < 0) throw InputError("robot " + a.name + ": not a robot type of the setting");
    Agent agent;
    agent.name = a.name;
    agent.roadmap = s.types[std::size_t(type)].roadmap;
    agent.start = agent.goal = 0;  // the tables do not depend on starts and goals
    team.agents.push_back(std::move(agent));
    bodies.push_back(s.types[std::size_t(type)].body);
  }
  const auto t0 = std::chrono::steady_clock::now();
  try {
    out.conflicts = std::make_shared<RoadmapConflictChecker>(team, bodies, spec.edge_check,
                                                             termination, options.budget);
  } catch (const BudgetError& e) {
    throw BudgetError(spec.source.empty() ? std::string(e.what()) : spec.source + ": " + e.what());
  }
  out.conflict_table_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

InstanceOutcome runProblemInstance(const InstanceTask& task, const SharedProblem& shared,
                                   DistanceCache* distances) {
  InstanceOutcome out;
  out.row = instanceRow(task, row_status::kError);
  recordRepresentation(out.row, shared.setting->representation);
  out.row.conflict_table_s = shared.conflict_table_s;
  Termination termination;
  task.cpu_time_limit ? termination.setCpuTimeLimit(task.time_limit_s)
                      : termination.setTimeLimit(task.time_limit_s);
  termination.setStopFlag(task.stop);
  Problem problem;
  std::unique_ptr<Solver> solver;
  try {
    solver = makeSolver(task.series->solver, task.series->params);
    const std::vector<AgentSpec>& team = shared.setting->spec.agents;
    if (task.agents > int(team.size())) {
      throw InputError("the problem has " + std::to_string(team.size()) + " robots");
    }
    BuildOptions options;
    options.termination = &termination;
    options.conflicts = shared.conflicts;
    problem = buildProblem(shared.setting, {team.begin(), team.begin() + task.agents}, options);
  } catch (const InputError& e) {
    out.message = e.what();
    return out;
  } catch (const Interrupted& e) {
    out.row.status = toString(e.reason() == StopReason::Interrupted ? SolveStatus::Interrupted
                                                                    : SolveStatus::Timeout);
    out.message = std::string("stopped during setup: ") + e.what();
    return out;
  }
  return solveProblem(task, problem, *solver, termination, distances, std::move(out));
}

InstanceOutcome runInstance(const InstanceTask& task, std::shared_ptr<const ProblemSetting> setting,
                            const Scenario& scenario, DistanceCache* distances) {
  InstanceOutcome out;
  const Representation representation = setting->representation;
  // As for `mrmp solve`, the limit covers the instance's own setup (its conflict checker) and
  // the search; the shared setting and distance tables were built once, before.
  Termination termination;
  task.cpu_time_limit ? termination.setCpuTimeLimit(task.time_limit_s)
                      : termination.setTimeLimit(task.time_limit_s);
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
    recordRepresentation(out.row, representation);
    out.message = e.what();
    return out;
  } catch (const Interrupted& e) {
    out.row =
        instanceRow(task, toString(e.reason() == StopReason::Interrupted ? SolveStatus::Interrupted
                                                                         : SolveStatus::Timeout));
    recordRepresentation(out.row, representation);
    out.message = std::string("stopped during setup: ") + e.what();
    return out;
  }
  out.row = instanceRow(task, row_status::kError);
  recordRepresentation(out.row, problem.representation);
  out.row.conflict_table_s = problem.representation.conflict_table_s;
  return solveProblem(task, problem, *solver, termination, distances, std::move(out));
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
