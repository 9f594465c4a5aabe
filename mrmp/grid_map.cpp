#include "mrmp/grid_map.hpp"

#include <algorithm>
#include <stdexcept>

namespace mrmp {

GridMap::GridMap(int width, int height) : width_(width), height_(height) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("GridMap: size must be positive");
  cells_.assign(std::size_t(width) * height, 0);
}

void GridMap::setBlocked(int x, int y, bool blocked) {
  if (!inside(x, y)) throw std::out_of_range("GridMap::setBlocked: cell outside the grid");
  cells_[std::size_t(y) * width_ + x] = blocked ? 1 : 0;
}

std::size_t GridMap::numPassable() const noexcept {
  return static_cast<std::size_t>(std::count(cells_.begin(), cells_.end(), 0));
}

}  // namespace mrmp
