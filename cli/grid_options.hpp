#pragma once
// Command-line options shared by the subcommands that load a MovingAI problem.

#include <cstddef>
#include <string>

#include <CLI/CLI.hpp>

#include "mrmp/envs/problem.hpp"
#include "mrmp/roadmaps/build_budget.hpp"

namespace mrmp::cli {

/// --map, --scen, --agents, --resolution, --footprint, --edge-check, --max-vertices.
struct GridOptions {
  std::string map;
  std::string scen;
  int agents = 0;
  int resolution = 1;
  double footprint = 0.5;
  std::string edge_check = "midpoint";
  std::size_t max_vertices = BuildBudget::kDefaultMaxVertices;

  /// The registered options (null before addGridOptions); count() says whether one was given.
  CLI::Option* map_option = nullptr;
  CLI::Option* scen_option = nullptr;
  CLI::Option* agents_option = nullptr;
  CLI::Option* resolution_option = nullptr;
  CLI::Option* footprint_option = nullptr;
  CLI::Option* edge_check_option = nullptr;

  /// The settings these options describe.
  GridSettings settings() const;
};

/// Registers the options on `app`.
void addGridOptions(CLI::App& app, GridOptions& options);

/// Registers --max-vertices (the BuildBudget of roadmaps and conflict tables) on `app`.
CLI::Option* addMaxVerticesOption(CLI::App& app, std::size_t& max_vertices);

/// The one-line message of a BudgetError, naming the option that raises the budget.
std::string budgetMessage(const BudgetError& e);

/// Parses "midpoint" or "swept"; throws InputError otherwise.
EdgeCheck parseEdgeCheck(const std::string& s);

}  // namespace mrmp::cli
