#pragma once
// Command-line options shared by `solve` and `validate`: a MovingAI instance (--map, --scen,
// --agents, --resolution) or a problem file (--problem), and the edge check.

#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "cli/grid_options.hpp"
#include "envs/grid_problem.hpp"
#include "envs/problem_file.hpp"

namespace mrmp::cli {

/// The grid options plus --problem.
struct ProblemOptions {
  GridOptions grid;
  std::string problem;
};

/// A loaded problem of either kind, seen through the core interfaces.
struct LoadedProblem {
  std::string name;
  const Instance* instance = nullptr;
  const ConflictChecker* conflicts = nullptr;
  const GeometricModel* geometry = nullptr;
  EdgeCheck edge_check = EdgeCheck::Midpoint;
  double cost_unit = 1.0;      ///< timesteps per reported cost unit (r for grids)
  std::size_t vertices = 0;    ///< roadmap vertices (all robot types)
  int resolution = 0;          ///< grids only
  double build_seconds = 0.0;  ///< roadmap and conflict-table construction
  std::shared_ptr<GridProblem> grid;
  std::shared_ptr<RobotProblem> robots;
};

/// Registers --map/--scen/--agents/--resolution/--footprint/--edge-check/--max-vertices and
/// --problem.
void addProblemOptions(CLI::App& app, ProblemOptions& options);

/// Loads the problem the options name. Throws InputError when neither kind is given, when an
/// option of the MovingAI kind (--map, --scen, --agents, --resolution, --footprint) is given with
/// --problem, and for a build over the --max-vertices budget (the message names the option);
/// and Interrupted when `termination` (may be null) says stop while roadmaps and conflict
/// tables are built.
LoadedProblem loadProblem(const ProblemOptions& options, const Termination* termination = nullptr);

}  // namespace mrmp::cli
