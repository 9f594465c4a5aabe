#include "cli/grid_options.hpp"

#include <limits>
#include <string>

#include "cli/number_checks.hpp"
#include "mrmp/error.hpp"

namespace mrmp::cli {

EdgeCheck parseEdgeCheck(const std::string& s) {
  if (s == "midpoint") return EdgeCheck::Midpoint;
  if (s == "swept") return EdgeCheck::Swept;
  throw InputError("--edge-check must be midpoint or swept, got '" + s + "'");
}

GridSettings GridOptions::settings() const {
  GridSettings s;
  s.resolution = resolution;
  s.footprint = footprint;
  s.edge_check = parseEdgeCheck(edge_check);
  s.budget = BuildBudget::forVertices(max_vertices);
  return s;
}

CLI::Option* addMaxVerticesOption(CLI::App& app, std::size_t& max_vertices) {
  const std::string help =
      "Refuse, before building, roadmaps predicted to have more than N vertices in all, more "
      "than " +
      std::to_string(BuildBudget::kEdgesPerVertex) +
      " N edges, or conflict tables of more than N places (the default is about 2.5 GB for a "
      "grid roadmap)";
  return app.add_option("--max-vertices", max_vertices, help)
      ->check(integerIn(1, std::numeric_limits<long long>::max()))
      ->capture_default_str();
}

std::string budgetMessage(const BudgetError& e) {
  return std::string(e.what()) + " (--max-vertices)";
}

void addGridOptions(CLI::App& app, GridOptions& o) {
  o.map_option = app.add_option("-m,--map", o.map, "MovingAI .map file")->check(CLI::ExistingFile);
  o.scen_option =
      app.add_option("-a,--scen", o.scen, "MovingAI .scen file (its first --agents lines)")
          ->check(CLI::ExistingFile);
  o.agents_option =
      app.add_option("-k,--agents", o.agents, "Number of agents")->check(integerAtLeast(1));
  // No fixed upper bound: --max-vertices limits what a resolution may build.
  o.resolution_option = app.add_option("-r,--resolution", o.resolution,
                                       "Lattice points per cell (see --max-vertices)")
                            ->check(integerAtLeast(1))
                            ->capture_default_str();
  o.footprint_option =
      app.add_option("--footprint", o.footprint, "Side of the square robot, in cells")
          ->check(numberIn(0.0, 1.0, true))
          ->capture_default_str();
  o.edge_check_option =
      app.add_option("--edge-check", o.edge_check, "Motion conflicts: midpoint or swept")
          ->check(CLI::IsMember({"midpoint", "swept"}))
          ->capture_default_str();
  addMaxVerticesOption(app, o.max_vertices);
}

}  // namespace mrmp::cli
