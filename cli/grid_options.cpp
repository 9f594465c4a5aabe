#include "cli/grid_options.hpp"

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
  return s;
}

void addGridOptions(CLI::App& app, GridOptions& o) {
  app.add_option("-m,--map", o.map, "MovingAI .map file")->check(CLI::ExistingFile);
  app.add_option("-a,--scen", o.scen, "MovingAI .scen file (its first --agents lines)")
      ->check(CLI::ExistingFile);
  app.add_option("-k,--agents", o.agents, "Number of agents")->check(integerAtLeast(1));
  app.add_option("-r,--resolution", o.resolution, "Lattice points per cell")
      ->check(integerIn(1, 64))
      ->capture_default_str();
  app.add_option("--footprint", o.footprint, "Side of the square robot, in cells")
      ->check(numberIn(0.0, 1.0, true))
      ->capture_default_str();
  app.add_option("--edge-check", o.edge_check, "Motion conflicts: midpoint or swept")
      ->check(CLI::IsMember({"midpoint", "swept"}))
      ->capture_default_str();
}

}  // namespace mrmp::cli
