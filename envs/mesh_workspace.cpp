#include "mrmp/envs/mesh_workspace.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include "mrmp/geometry/mesh_loader.hpp"
#include "mrmp/error.hpp"

namespace mrmp {
namespace {

std::string format(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

void checkBounds(const WorkspaceBounds& b) {
  const bool finite = std::isfinite(b.min_x) && std::isfinite(b.min_y) && std::isfinite(b.max_x) &&
                      std::isfinite(b.max_y);
  const bool bounded = std::max({std::abs(b.min_x), std::abs(b.min_y), std::abs(b.max_x),
                                 std::abs(b.max_y)}) <= kMaxCoordinate;
  if (!finite || !bounded || !(b.min_x < b.max_x) || !(b.min_y < b.max_y)) {
    throw InputError("workspace bounds must be finite, within the coordinate bound " +
                     format(kMaxCoordinate) + " and min < max, got [" + format(b.min_x) + ", " +
                     format(b.max_x) + "] x [" + format(b.min_y) + ", " + format(b.max_y) + "]");
  }
  if (b.walls && !(b.wall_thickness > 0 && b.wall_thickness <= kMaxCoordinate)) {
    throw InputError("workspace wall thickness must be positive and at most " +
                     format(kMaxCoordinate) + ", got " + format(b.wall_thickness));
  }
}

void addWall(ObstacleSet& set, double x0, double y0, double x1, double y1) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translate(Eigen::Vector3d((x0 + x1) / 2, (y0 + y1) / 2, 0.0));
  set.add(Shape::box(x1 - x0, y1 - y0, kWallHeight), pose);
}

Workspace finish(std::shared_ptr<ObstacleSet> set, const WorkspaceBounds& b) {
  if (b.walls) {
    const double t = b.wall_thickness;
    addWall(*set, b.min_x - t, b.min_y - t, b.max_x + t, b.min_y);  // south, with the corners
    addWall(*set, b.min_x - t, b.max_y, b.max_x + t, b.max_y + t);  // north, with the corners
    addWall(*set, b.min_x - t, b.min_y, b.min_x, b.max_y);          // west
    addWall(*set, b.max_x, b.min_y, b.max_x + t, b.max_y);          // east
  }
  Workspace ws;
  ws.obstacles = std::move(set);
  ws.min_x = b.min_x;
  ws.min_y = b.min_y;
  ws.max_x = b.max_x;
  ws.max_y = b.max_y;
  return ws;
}

}  // namespace

Workspace meshWorkspace(const std::vector<MeshObstacle>& obstacles, const WorkspaceBounds& bounds) {
  checkBounds(bounds);
  auto set = std::make_shared<ObstacleSet>();
  std::map<std::string, std::shared_ptr<const TriangleMesh>> meshes;
  for (const MeshObstacle& obstacle : obstacles) {
    if (!obstacle.scale.allFinite() || (obstacle.scale.array() == 0.0).any()) {
      throw InputError("mesh obstacle " + obstacle.file + ": scale must be finite and non-zero");
    }
    if (!obstacle.pose.matrix().allFinite()) {
      throw InputError("mesh obstacle " + obstacle.file + ": pose must be finite");
    }
    auto it = meshes.find(obstacle.file);
    if (it == meshes.end()) it = meshes.emplace(obstacle.file, loadMesh(obstacle.file)).first;
    try {
      // Rejects vertices that the pose and scale move beyond kMaxCoordinate.
      set->add(Shape::meshShape(it->second, obstacle.scale), obstacle.pose);
    } catch (const std::invalid_argument& e) {
      throw InputError("mesh obstacle " + obstacle.file + ": " + e.what());
    }
  }
  return finish(std::move(set), bounds);
}

Workspace boxWorkspace(const std::vector<std::pair<Eigen::Vector3d, Eigen::Isometry3d>>& boxes,
                       const WorkspaceBounds& bounds) {
  checkBounds(bounds);
  auto set = std::make_shared<ObstacleSet>();
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const auto& [size, pose] = boxes[i];
    try {
      set->add(Shape::box(size.x(), size.y(), size.z()), pose);
    } catch (const std::invalid_argument& e) {
      throw InputError("box obstacle " + std::to_string(i + 1) + ": " + e.what());
    }
  }
  return finish(std::move(set), bounds);
}

}  // namespace mrmp
