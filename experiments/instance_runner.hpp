#pragma once
/// \file
/// One instance of a sweep, run in the current process: build, solve, validate, make its row.

#include <atomic>
#include <memory>
#include <string>

#include "mrmp/envs/problem.hpp"
#include "mrmp/experiments/child_process.hpp"
#include "mrmp/experiments/result_row.hpp"
#include "mrmp/experiments/series_schedule.hpp"
#include "mrmp/solvers/distance_table.hpp"

namespace mrmp {

/// An instance of a series and its limits.
struct InstanceTask {
  const Series* series = nullptr;  ///< the series (must outlive the task)
  int agents = 0;                  ///< the first `agents` agents of the scenario
  double time_limit_s = 0.0;       ///< deadline of the instance's setup and search
  /// Whether time_limit_s counts the CPU time of the thread that runs the instance instead of
  /// wall time (Termination::setCpuTimeLimit).
  bool cpu_time_limit = false;
  EdgeCheck edge_check = EdgeCheck::Midpoint;  ///< recorded in the row (the setting's check)
  const std::atomic<bool>* stop = nullptr;     ///< optional stop flag for the solver
  /// Series of kAutoSolver: the solver the advice chose (cbs or cbswp), run with its defaults;
  /// the row keeps algorithm auto and adds autoChoiceParam(chosen) to its params.
  std::string chosen;
};

/// The part of a robot problem's instances that a sweep builds once per (problem,
/// representation) in the parent process and shares (copy-on-write) with every child: the
/// setting, built with every robot of the problem (PRMs hold all their starts and goals), and the
/// conflict tables of its robot types, whose agent i is the problem's robot i.
struct SharedProblem {
  std::shared_ptr<const ProblemSetting> setting;     ///< roadmaps of every robot type
  std::shared_ptr<const ConflictChecker> conflicts;  ///< tables for every robot, by index
  double conflict_table_s = 0.0;                     ///< seconds to build `conflicts`
};

/// Builds the SharedProblem of `spec` (a prm, prm_star or lattice problem): buildSetting, then a
/// RoadmapConflictChecker for one agent per robot of the spec (its roadmap and body; the tables
/// depend on the robot types only). Throws as buildSetting and the checker do (InputError,
/// BudgetError, Interrupted when `termination`, may be null, says stop).
SharedProblem buildSharedProblem(const ProblemSpec& spec, const Termination* termination);

/// What running an instance gives: its row (without provenance and peak memory) and, for an
/// error, a one-line message.
struct InstanceOutcome {
  ResultRow row;
  std::string message;
};

/// The row of `task` with its identity (map, resolution, scenario, algorithm, agents, params,
/// seed, time limit, edge check) filled in and `status` set; no statistics.
ResultRow instanceRow(const InstanceTask& task, const std::string& status);

/// Builds the problem of `task` on `setting` (a grid setting of the series' map and resolution)
/// and `scenario`, solves it with a new solver and
/// validates a solution with validateSolution. The time limit starts before the problem is
/// built (its conflict checker counts, the shared `setting` and `distances` do not); the row's
/// time is the solver's runtime (the search), as in the study. An instance that cannot be built
/// (InputError) is an `error` row with the message; one stopped while built is a `timeout` (or
/// `interrupted`) row with time 0 and a message naming the step. std::bad_alloc propagates
/// (the caller records out of memory). `distances` may be null.
InstanceOutcome runInstance(const InstanceTask& task, std::shared_ptr<const ProblemSetting> setting,
                            const Scenario& scenario, DistanceCache* distances);

/// Builds the problem of the first `task.agents` robots of `shared` (its conflict tables shared,
/// not rebuilt), solves and validates it as runInstance does. The row records the
/// representation (`task.series->roadmap`, the setting's vertex and edge counts, its build time
/// and `shared.conflict_table_s`); costs are in timesteps. An instance that cannot be built
/// (InputError: a start the roadmap does not connect to its goal, robots colliding at their
/// starts) is an `error` row with the message.
InstanceOutcome runProblemInstance(const InstanceTask& task, const SharedProblem& shared,
                                   DistanceCache* distances);

/// Sets the representation columns of `row` from `representation` (counts and roadmap time).
void recordRepresentation(ResultRow& row, const Representation& representation);

/// The outcome of a child process that ran `task` and sent encodeOutcome's text: that outcome
/// when it exited normally; otherwise a `killed` row (we killed it), an `out_of_memory` row (a
/// SIGKILL we did not send: the kernel's OOM killer) or a `crash` row (another signal, an exit
/// code, unreadable output), with the child's wall time. The row's peak_rss_mb is the child's.
InstanceOutcome childOutcome(const InstanceTask& task, const ChildExit& exit);

/// The outcome as text for a pipe: the CSV line of the row, then the message line.
std::string encodeOutcome(const InstanceOutcome& outcome);

/// The outcome from encodeOutcome's text. Throws InputError for malformed text.
InstanceOutcome decodeOutcome(const std::string& text);

}  // namespace mrmp
