#pragma once
/// \file
/// MovingAI problems on the hybrid grid roadmap: map + resolution + scenario -> instance,
/// conflict checker and geometric model.

#include <memory>
#include <string>

#include "envs/fcl_geometric_model.hpp"
#include "envs/lattice_conflict_checker.hpp"
#include "envs/movingai.hpp"
#include "envs/robot_body.hpp"
#include "envs/workspace.hpp"
#include "mrmp/conflict_checker.hpp"
#include "mrmp/geometric_model.hpp"
#include "mrmp/grid_map.hpp"
#include "mrmp/instance.hpp"
#include "mrmp/termination.hpp"
#include "roadmaps/hybrid_grid_roadmap.hpp"

namespace mrmp {

/// How a grid map is turned into a roadmap and a conflict model.
struct GridSettings {
  int resolution = 1;                          ///< lattice points per cell
  double footprint = 0.5;                      ///< side of the square robot (cells)
  EdgeCheck edge_check = EdgeCheck::Midpoint;  ///< motion conflicts: midpoints or swept
  CollisionTolerances tolerances;
  BuildBudget budget;  ///< size of the roadmap, checked before it is built (BudgetError)
};

/// A map with its roadmap, robot and workspace: everything that does not depend on the agents,
/// built once and shared by every instance on that map and resolution.
class GridSetting {
 public:
  /// Builds the hybrid grid roadmap of `map`. Throws InputError for bad settings, BudgetError
  /// (before building) for a roadmap predicted over `settings.budget`, and Interrupted when
  /// `termination` (may be null; checked every lattice row) says stop.
  GridSetting(GridMap map, const GridSettings& settings, const Termination* termination = nullptr);

  /// The map.
  const GridMap& map() const noexcept { return map_; }
  /// The settings.
  const GridSettings& settings() const noexcept { return settings_; }
  /// The roadmap and its lattice bookkeeping.
  const HybridGridRoadmap& grid() const noexcept { return grid_; }
  /// The roadmap.
  const std::shared_ptr<const Roadmap>& roadmap() const noexcept { return grid_.roadmap; }
  /// The square robot.
  const std::shared_ptr<const RobotBody>& robot() const noexcept { return robot_; }
  /// Blocked cells as FCL boxes.
  const Workspace& workspace() const noexcept { return workspace_; }
  /// Connected component of each roadmap vertex.
  std::uint32_t component(VertexId v) const noexcept { return component_[v]; }

 private:
  GridMap map_;
  GridSettings settings_;
  HybridGridRoadmap grid_;
  std::shared_ptr<const RobotBody> robot_;
  Workspace workspace_;
  std::vector<std::uint32_t> component_;
};

/// An instance on a GridSetting with its conflict checker and geometric model.
struct GridProblem {
  std::shared_ptr<const GridSetting> setting;
  std::vector<ScenarioEntry> entries;  ///< the agents' scenario lines
  Instance instance;
  std::unique_ptr<ConflictChecker> conflicts;
  std::unique_ptr<GeometricModel> geometry;
};

/// The first `agents` agents of `scenario` on `setting`. Each scenario cell maps to the vertex at
/// the cell's centre. Throws ParseError naming the scenario file and line for a start or goal
/// that is blocked or off the roadmap, duplicate starts or goals, a goal unreachable from its
/// start, or a scenario for a map of another size. Throws Interrupted when `termination` (may be
/// null) says stop while the conflict checker is built.
GridProblem makeGridProblem(std::shared_ptr<const GridSetting> setting, const Scenario& scenario,
                            int agents, const Termination* termination = nullptr);

/// Loads map and scenario files and builds the problem in one go, checking `termination` (may
/// be null) throughout. A BudgetError names the map file.
GridProblem loadGridProblem(const std::string& map_file, const std::string& scen_file, int agents,
                            const GridSettings& settings, const Termination* termination = nullptr);

}  // namespace mrmp
