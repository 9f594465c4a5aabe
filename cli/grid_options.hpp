#pragma once
// Command-line options shared by the subcommands that load a MovingAI problem.

#include <string>

#include <CLI/CLI.hpp>

#include "envs/grid_problem.hpp"

namespace mrmp::cli {

/// --map, --scen, --agents, --resolution, --footprint, --edge-check.
struct GridOptions {
  std::string map;
  std::string scen;
  int agents = 0;
  int resolution = 1;
  double footprint = 0.5;
  std::string edge_check = "midpoint";

  /// The settings these options describe.
  GridSettings settings() const;
};

/// Registers the options on `app`.
void addGridOptions(CLI::App& app, GridOptions& options);

/// Parses "midpoint" or "swept"; throws InputError otherwise.
EdgeCheck parseEdgeCheck(const std::string& s);

}  // namespace mrmp::cli
