#pragma once
/// \file
/// What a problem is made of, as plain values: the workspace, the robots with their starts and
/// goals, and the roadmap to build. Code fills these in directly; parseProblemFile
/// (envs/problem_file.hpp) and movingAiSpec (envs/problem.hpp) fill them from files. Nothing here
/// is built or loaded: buildSetting and buildProblem (envs/problem.hpp) do that.

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mrmp/envs/mesh_workspace.hpp"
#include "mrmp/envs/robot_body.hpp"
#include "mrmp/geometric_model.hpp"
#include "mrmp/grid_map.hpp"

namespace mrmp {

/// The kind of roadmap every robot type plans on.
enum class RoadmapKind {
  Grid,     ///< the study's hybrid grid roadmap of a MovingAI map (square robots only)
  Prm,      ///< OMPL PRM: a fixed number of nearest neighbours per vertex
  PrmStar,  ///< OMPL PRM*: the number of neighbours grows with log(vertices)
  Lattice,  ///< a 4-connected lattice of points over the workspace (R2)
};

/// "grid", "prm", "prmstar" or "lattice".
std::string toString(RoadmapKind kind);

/// Lines of the problem file that roadmap values were read from (0: not from a file), so that
/// errors found while building (budgets, an origin beyond the bounds) name them.
struct RoadmapSpecLines {
  int roadmap = 0;   ///< the `roadmap` mapping
  int vertices = 0;  ///< roadmap.vertices
  int k = 0;         ///< roadmap.k
  int spacing = 0;   ///< roadmap.spacing
  int origin = 0;    ///< roadmap.origin
};

/// The roadmap of every robot type. Only the fields of `kind` are used.
struct RoadmapSpec {
  RoadmapKind kind = RoadmapKind::Prm;  ///< which roadmap
  // grid
  int resolution = 1;      ///< grid: lattice points per cell along each axis (>= 1)
  double footprint = 0.5;  ///< grid: side of the square robot in cells (the roadmap depends on it)
  // prm, prmstar
  std::uint64_t vertices = 200;  ///< prm/prmstar: vertices per robot type, starts/goals included
  unsigned k = 10;               ///< prm: nearest neighbours each new vertex tries (>= 1)
  double max_edge_length = 0;    ///< prm/prmstar: longest edge (translation); 0 = no limit
  std::uint64_t seed = 1;        ///< prm/prmstar: seed of the sampler
  // lattice
  double spacing = 1.0;                         ///< lattice: distance between lattice points
  std::optional<std::array<double, 2>> origin;  ///< lattice: point (0, 0); default bounds' min
  // timing of prm, prmstar and lattice edges
  double speed = 1.0;          ///< distance per timestep: durations = ceil(length / speed)
  double angular_speed = 1.0;  ///< radians per timestep (SE2)
  RoadmapSpecLines lines;      ///< where the values were read from (not compared)
};

/// The obstacles: a MovingAI map (blocked cells as boxes) or meshes within bounds.
struct WorkspaceSpec {
  std::string map_file;                ///< a MovingAI map file, or empty
  std::shared_ptr<const GridMap> map;  ///< the map already loaded (used instead of map_file)
  std::vector<MeshObstacle> meshes;    ///< mesh obstacles (without a map)
  WorkspaceBounds bounds;              ///< free space of a mesh workspace; walls around it
  int line = 0;                        ///< line of `workspace` in the problem file (0: none)
};

/// A robot model: a URDF file, or the study's square footprint when `urdf` is empty. Robots with
/// equal models form one robot type and share its roadmap.
struct RobotSpec {
  std::string urdf;        ///< URDF file (absolute, or relative to the working directory)
  double footprint = 0.5;  ///< side of the square robot in cells, when `urdf` is empty
};

/// One agent: a robot with its start and goal.
struct AgentSpec {
  /// Name in messages and plans; empty: "agent i" (MovingAI agents, by their index).
  std::string name;
  RobotSpec robot;  ///< the robot model
  /// Start configuration: (x, y) or (x, y, yaw) in world units for prm/prmstar/lattice
  /// roadmaps (yaw only with rotation); the cell (column, row) for grid roadmaps.
  std::vector<double> start;
  std::vector<double> goal;  ///< goal configuration, as `start`
  std::string source;        ///< the file the agent was read from (scenario or problem file)
  int line = 0;              ///< its line in `source` (0: not from a file)
};

/// A whole problem.
struct ProblemSpec {
  std::string name;               ///< name of the problem (results and plans name it)
  std::string source;             ///< the problem file it was read from, or empty
  WorkspaceSpec workspace;        ///< the obstacles
  std::vector<AgentSpec> agents;  ///< the team, in id order
  bool rotation = true;           ///< prm/prmstar: SE(2) roadmaps; false: R(2), yaw fixed at 0
  RoadmapSpec roadmap;            ///< the roadmap of every robot type
  EdgeCheck edge_check = EdgeCheck::Midpoint;  ///< motion conflicts: midpoints or swept
  CollisionTolerances tolerances;              ///< obstacle and robot clearances
};

/// Equal content: every field except the `source` and line fields (where a spec was read from).
/// Mesh poses are compared exactly.
bool operator==(const RoadmapSpec& a, const RoadmapSpec& b);
/// As for RoadmapSpec; maps compare by file name and by the loaded map's address.
bool operator==(const WorkspaceSpec& a, const WorkspaceSpec& b);
/// Same model.
bool operator==(const RobotSpec& a, const RobotSpec& b);
/// Same name, model, start and goal.
bool operator==(const AgentSpec& a, const AgentSpec& b);
/// Equal content, see above.
bool operator==(const ProblemSpec& a, const ProblemSpec& b);

}  // namespace mrmp
