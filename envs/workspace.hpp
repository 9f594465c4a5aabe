#pragma once
/// \file
/// The static world robots move in.

#include <memory>

#include "mrmp/geometry/obstacle_set.hpp"
#include "mrmp/grid_map.hpp"

namespace mrmp {

/// Static obstacles and the planar bounds of the free space.
struct Workspace {
  std::shared_ptr<const ObstacleSet> obstacles;
  double min_x = 0.0;
  double min_y = 0.0;
  double max_x = 0.0;
  double max_y = 0.0;
};

/// The workspace of a grid map: every blocked cell (x, y) is the box [x, x+1] x [y, y+1] x
/// [-0.5, 0.5] (horizontal runs of blocked cells are merged into one box), and a one-cell wall
/// surrounds the map. Bounds are [0, width] x [0, height].
Workspace gridWorkspace(const GridMap& map);

}  // namespace mrmp
