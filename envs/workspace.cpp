#include "mrmp/envs/workspace.hpp"

namespace mrmp {
namespace {

void addBox(ObstacleSet& set, double x0, double y0, double x1, double y1) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translate(Eigen::Vector3d((x0 + x1) / 2, (y0 + y1) / 2, 0.0));
  set.add(Shape::box(x1 - x0, y1 - y0, 1.0), pose);
}

}  // namespace

Workspace gridWorkspace(const GridMap& map) {
  auto set = std::make_shared<ObstacleSet>();
  const int w = map.width();
  const int h = map.height();
  for (int y = 0; y < h; ++y) {
    int x = 0;
    while (x < w) {
      if (!map.blocked(x, y)) {
        ++x;
        continue;
      }
      int end = x;
      while (end < w && map.blocked(end, y)) ++end;
      addBox(*set, x, y, end, y + 1);
      x = end;
    }
  }
  // The border: outside the map counts as blocked.
  addBox(*set, -1, -1, w + 1, 0);
  addBox(*set, -1, h, w + 1, h + 1);
  addBox(*set, -1, 0, 0, h);
  addBox(*set, w, 0, w + 1, h);
  Workspace ws;
  ws.obstacles = std::move(set);
  ws.max_x = w;
  ws.max_y = h;
  return ws;
}

}  // namespace mrmp
