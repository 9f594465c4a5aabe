#pragma once
/// \file
/// Workspaces built from mesh files or boxes, with optional walls around their bounds.

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "mrmp/envs/workspace.hpp"

namespace mrmp {

/// One static obstacle read from a mesh file (see loadMesh).
struct MeshObstacle {
  std::string file;                                        ///< mesh file (OBJ, STL, DAE...)
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< mesh frame in the world
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();         ///< applied in the mesh frame
};

/// The planar bounds of a workspace.
struct WorkspaceBounds {
  double min_x = 0.0;  ///< smallest x of the free space
  double min_y = 0.0;  ///< smallest y of the free space
  double max_x = 0.0;  ///< largest x of the free space (> min_x)
  double max_y = 0.0;  ///< largest y of the free space (> min_y)
  /// Whether to surround the bounds with four walls so that robots cannot leave: boxes of
  /// thickness `wall_thickness` just outside the bounds (their inner faces on the bound lines,
  /// so touching a bound counts as a collision), z in [-kWallHeight / 2, kWallHeight / 2].
  bool walls = true;
  /// Thickness of the walls.
  double wall_thickness = 0.5;
};

/// Height of the walls of WorkspaceBounds, centred at z = 0: well above any robot's.
inline constexpr double kWallHeight = 10.0;

/// A workspace of mesh obstacles within `bounds`. Each mesh is loaded once per distinct file.
/// Throws InputError for bounds that are not finite, beyond kMaxCoordinate or empty (min >=
/// max), a wall thickness that is not positive (or beyond kMaxCoordinate) when walls are wanted,
/// a scale that is not finite and non-zero, a pose that is not finite, or a pose and scale that
/// move a vertex beyond kMaxCoordinate (each naming the mesh file); and ParseError for a mesh
/// that cannot be loaded or that loadMesh rejects (non-finite or out-of-range vertices, bad
/// face indices, no triangle of non-zero area...). Every obstacle given is in the workspace:
/// none is ever left out. Relative file names are relative to the current folder.
Workspace meshWorkspace(const std::vector<MeshObstacle>& obstacles, const WorkspaceBounds& bounds);

/// A workspace of box obstacles within `bounds`: each entry is a box's full side lengths and
/// its pose (the box is centred on the pose's origin). Throws InputError for bad bounds (as
/// meshWorkspace), a box side that is not finite and positive, or a pose that is not finite or
/// beyond kMaxCoordinate (naming the box by its 1-based position).
Workspace boxWorkspace(const std::vector<std::pair<Eigen::Vector3d, Eigen::Isometry3d>>& boxes,
                       const WorkspaceBounds& bounds);

}  // namespace mrmp
