#pragma once
// Command-line options shared by `solve` and `validate`: a MovingAI instance (--map, --scen,
// --agents, --resolution) or a problem file (--problem), and the edge check.

#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "cli/grid_options.hpp"
#include "mrmp/envs/problem.hpp"

namespace mrmp::cli {

/// The grid options plus --problem.
struct ProblemOptions {
  GridOptions grid;
  std::string problem;
};

/// Registers --map/--scen/--agents/--resolution/--footprint/--edge-check/--max-vertices and
/// --problem.
void addProblemOptions(CLI::App& app, ProblemOptions& options);

/// Builds the problem the options name: a problem file (its edge check replaced by
/// --edge-check when given) or a MovingAI instance. Throws InputError when neither kind is
/// given, when an option of the MovingAI kind (--map, --scen, --agents, --resolution,
/// --footprint) is given with --problem, and for a build over the --max-vertices budget (the
/// message names the option); and Interrupted when `termination` (may be null) says stop while
/// roadmaps and conflict tables are built.
Problem loadProblem(const ProblemOptions& options, const Termination* termination = nullptr);

/// Seconds spent building the problem's roadmaps and conflict tables.
double buildSeconds(const Problem& problem);

}  // namespace mrmp::cli
