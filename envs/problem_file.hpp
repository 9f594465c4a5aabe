#pragma once
/// \file
/// Robot problems described in YAML files: a workspace, a team of URDF robots with start and
/// goal configurations, and the roadmap to build for each robot type.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "envs/robot_body.hpp"
#include "envs/workspace.hpp"
#include "mrmp/conflict_checker.hpp"
#include "mrmp/geometric_model.hpp"
#include "mrmp/instance.hpp"
#include "mrmp/termination.hpp"
#include "roadmaps/build_budget.hpp"

namespace mrmp {

/// How loadProblemFile builds a problem.
struct ProblemFileOptions {
  std::optional<EdgeCheck> edge_check;       ///< overrides the file's edge_check
  BuildBudget budget;                        ///< roadmap and conflict-table sizes
  const Termination* termination = nullptr;  ///< checked while roadmaps and tables are built
};

/// A loaded problem: the instance with its conflict model and geometry.
struct RobotProblem {
  std::string name;                                      ///< from the file (or its stem)
  Instance instance;                                     ///< one agent per robot
  std::vector<std::shared_ptr<const RobotBody>> bodies;  ///< per agent
  Workspace workspace;
  EdgeCheck edge_check = EdgeCheck::Midpoint;
  std::unique_ptr<ConflictChecker> conflicts;
  std::unique_ptr<GeometricModel> geometry;
  std::string roadmap_kind;  ///< prm, prmstar or lattice
  double build_seconds = 0;  ///< time spent building roadmaps and conflict tables
  int num_types = 0;         ///< robot types (each with its own roadmap)
};

/// Reads a problem file. Format (relative paths are relative to the file's folder):
/// ```yaml
/// name: warehouse-4
/// workspace:
///   map: maps/room.map                     # a MovingAI map (blocked cells as boxes), or
///   meshes: [{file: warehouse.obj, pose: [x, y, z, yaw], scale: [1, 1, 1]}]
///   bounds: [min_x, min_y, max_x, max_y]   # required with meshes; walls are added around
/// robots:
///   - {name: r0, urdf: robots/disc.urdf, start: [x, y(, yaw)], goal: [x, y(, yaw)]}
/// rotation: true          # SE(2) roadmaps (x, y, yaw); false: R(2), yaw fixed at 0
/// roadmap:
///   kind: prm             # prm | prmstar | lattice
///   vertices: 300         # prm/prmstar: vertices per robot type (starts and goals included)
///   k: 10                 # prm: nearest neighbours
///   max_edge_length: 0    # prm/prmstar: 0 = no limit
///   seed: 1
///   spacing: 0.5          # lattice: distance between lattice points
///   origin: [x, y]        # lattice: position of lattice point (0, 0) (default: bounds' min)
///   speed: 1.0            # distance per timestep: edge durations = ceil(length / speed)
///   angular_speed: 1.0    # radians per timestep
/// edge_check: midpoint    # or swept
/// tolerances: {obstacle: 1e-6, robot: 1e-6}
/// ```
/// Robots with the same URDF file form one robot type and share one roadmap, which contains
/// all their starts and goals. Motions are checked against obstacles with the conservative swept
/// test. `edge_check` overrides the file's choice. Throws ParseError naming the file and line for
/// malformed YAML, unknown keys or bad values, and InputError (naming the robot) for a start or
/// goal in collision, two robots colliding at their starts or goals, or a goal the roadmap does
/// not connect to its start. Throws Interrupted when `termination` (may be null; checked while
/// roadmaps and conflict tables are built) says stop. Keys are unique in every mapping and robot
/// names in the team (a repeated one is a ParseError at its second line).
///
/// Sizes are checked against the options' budget before anything is built: `vertices` times the
/// number of robot types against max_vertices and that times `k` (PRM* : its k for `vertices`)
/// against max_edges; the lattice points of `spacing` over the bounds times the types against
/// max_vertices; and, once the roadmaps are built, the places of the conflict tables (vertices
/// and edge timesteps) against max_vertices. Over the budget is a BudgetError naming the file
/// and the line of the key.
RobotProblem loadProblemFile(const std::string& path, const ProblemFileOptions& options);

/// loadProblemFile with the default budget.
RobotProblem loadProblemFile(const std::string& path,
                             std::optional<EdgeCheck> edge_check = std::nullopt,
                             const Termination* termination = nullptr);

}  // namespace mrmp
