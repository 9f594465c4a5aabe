#pragma once
/// \file
/// Static obstacles as plane figures: grid cells merged into rectangles, meshes projected.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "mrmp/envs/problem.hpp"
#include "mrmp/geometry/shape.hpp"
#include "mrmp/grid_map.hpp"
#include "mrmp/viz/scene.hpp"

namespace mrmp::viz {

/// The blocked cells of `map` (cell (x, y) is the world square [x, x+1] x [y, y+1]) as few
/// rectangles: runs of blocked cells in a row, stacked over the rows where the same run repeats.
Obstacles gridObstacles(const GridMap& map, const Frame& frame);

/// A mesh placed in the world: its vertices scaled by `scale`, then moved by `pose`.
struct PlacedMesh {
  std::shared_ptr<const TriangleMesh> mesh;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
};

/// The footprints of meshes seen from above: each connected part of a mesh (triangles sharing
/// vertices) as its convex hull when its projected triangles cover that hull (boxes, pillars,
/// any convex part), else as its projected triangles.
Obstacles meshObstacles(const std::vector<PlacedMesh>& meshes, const Frame& frame);

/// A workspace as drawn: its frame and its obstacles.
struct WorkspaceDrawing {
  Frame frame;
  Obstacles obstacles;
};

/// The workspace of `setting`: on a MovingAI map, the map's frame (rows downwards) and blocked
/// cells; with meshes, y upwards and the meshes' footprints (each mesh file loaded once). The
/// walls around the bounds are the picture's edges. Throws ParseError for a mesh file that can no
/// longer be read.
WorkspaceDrawing workspaceDrawing(const ProblemSetting& setting);

}  // namespace mrmp::viz
