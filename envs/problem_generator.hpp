#pragma once
/// \file
/// Random robot problems: seeded, collision-free, pairwise-separated starts and goals for a
/// mixed team of URDF robots in a grid-map or mesh workspace, written as a problem file (the
/// format of envs/problem_file.hpp).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mrmp/envs/mesh_workspace.hpp"
#include "mrmp/geometric_model.hpp"

namespace mrmp {

/// What generateProblem makes.
struct ProblemGenParams {
  /// A MovingAI `.map` file (blocked cells as boxes, bounds from the map) or a mesh file (any
  /// other extension: OBJ, STL, DAE... as loadMesh reads), which then needs `bounds`.
  std::string workspace;
  /// The free floor of a mesh workspace, walled in as in a problem file (only min/max are
  /// used). Required for meshes: an obstacle mesh's bounding box is rarely the floor (the bundled
  /// warehouse's shelves span [0.8, 9.2] x [2, 8] of its 10 x 10 floor). Not allowed for maps.
  std::optional<WorkspaceBounds> bounds;
  /// URDF files, one per robot type. Robot i has type i % robots.size() (round-robin).
  std::vector<std::string> robots;
  int count = 0;                ///< robots in the team (>= 1)
  std::uint64_t seed = 1;       ///< seeds the placements and the file's roadmap seed
  std::string name;             ///< problem name; empty: the workspace's stem and the count
  std::string roadmap = "prm";  ///< prm | prmstar | lattice
  std::size_t vertices = 200;   ///< prm/prmstar: vertices per robot type
  unsigned k = 10;              ///< prm: nearest neighbours
  double spacing = 0.5;         ///< lattice: distance between lattice points
  /// SE(2) roadmaps with random start and goal yaws; unset: true for prm/prmstar, false for
  /// lattice (which must be R(2)).
  std::optional<bool> rotation;
  EdgeCheck edge_check = EdgeCheck::Midpoint;  ///< written into the file
  /// Whether each robot's goal must be reachable from its start in the free space of its type
  /// (alone, ignoring the other robots), as certified on a coarse grid (see generateProblem).
  /// Always on for lattice roadmaps, whose starts and goals must be lattice vertices.
  bool connected = true;
  /// Samples (starts and goals together) per robot before giving up.
  int max_attempts = 10000;
  /// Step of the coarse grid for `connected` with prm/prmstar (with rotation: 4 yaws per point);
  /// 0: 0.5 on maps (cell centres and cell sides), the longer side of the bounds / 64 on meshes
  /// (coarser when the grid would exceed 2^17 states). Lattice roadmaps use the lattice itself.
  double coarse_step = 0;
};

/// One robot of a generated team.
struct GeneratedRobot {
  std::string name;           ///< `<URDF stem>-<index>`
  std::string urdf;           ///< the URDF file as given in ProblemGenParams::robots
  std::vector<double> start;  ///< (x, y) or, with rotation, (x, y, yaw)
  std::vector<double> goal;   ///< same size as start
};

/// A generated problem: the file's text and the team it describes.
struct GeneratedProblem {
  std::string yaml;                    ///< the problem file
  std::vector<GeneratedRobot> robots;  ///< in file order
  bool rotation = true;                ///< SE(2) configurations
};

/// Generates a team of `params.count` robots in `params.workspace` and the problem file that
/// describes it, to be written at `out_file` (relative paths in the file - workspace, URDFs -
/// are relative to out_file's folder, so the text depends on where it will be written).
///
/// Placement: robots are placed one after another. A start or goal is drawn uniformly in the
/// bounds from a std::mt19937_64 seeded with `params.seed` (coordinates rounded to 1e-3, yaws
/// to 1e-3 rad in [-3.141, 3.141]; lattice: a uniform lattice point), and kept when it is
/// collision-free for the robot's type with the problem loader's own tests (RobotBody and the
/// workspace's ObstacleSet, touching an obstacle or a wall is a collision), does not collide
/// with another robot's start (goals: goal) as the loader's conflict model tests robots at
/// vertices, differs from the robot's start, and (with `connected`) is reachable: start and
/// goal lie in one connected component of a grid over the robot's configuration space whose
/// states are collision-free and whose edges are collision-free straight motions (proven by
/// clearance or by the conservative swept check). A start whose goals keep failing is replaced.
///
/// Guarantees: the same parameters and out_file give byte-identical text; every start and goal
/// passes the loader's checks (in the bounds, collision-free, starts and goals pairwise
/// separated), so the file loads unless the roadmap itself fails to connect a start and goal
/// (PRMs are random: raise `vertices`). With `connected`, each robot alone has a collision-free
/// path from start to goal; for lattice roadmaps the grid is the loader's lattice (same points,
/// 4-neighbours, swept motions), so the lattice connects every start to its goal. The team as a
/// whole may still have no solution (e.g. a robot parked at its goal blocking a corridor).
///
/// Throws InputError for bad parameters (no robots, count < 1, an unknown roadmap kind,
/// rotation with a lattice, bounds missing for a mesh or given for a map, fewer PRM vertices
/// than a type's starts and goals...), ParseError from loading the map, mesh or URDFs, and
/// InputError "the workspace is too crowded: placed N of K robots ..." when a robot finds no
/// place within `max_attempts` samples.
GeneratedProblem generateProblem(const ProblemGenParams& params, const std::string& out_file);

/// Writes `problem.yaml` to `out_file`; throws InputError when the file cannot be written.
void saveGeneratedProblem(const GeneratedProblem& problem, const std::string& out_file);

}  // namespace mrmp
