#pragma once
/// \file
/// A 2D occupancy grid (MovingAI maps).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace mrmp {

/// A width x height grid of passable or blocked cells.
///
/// Cell (x, y) is column x, row y, with (0, 0) the top-left cell of the file. In the world frame
/// cell (x, y) is the unit square [x, x+1] x [y, y+1], so its centre is (x + 0.5, y + 0.5).
class GridMap {
 public:
  GridMap() = default;
  /// A grid of passable cells.
  GridMap(int width, int height);

  /// Columns.
  int width() const noexcept { return width_; }
  /// Rows.
  int height() const noexcept { return height_; }
  /// Whether (x, y) lies on the grid.
  bool inside(int x, int y) const noexcept { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  /// Whether cell (x, y) is blocked; cells outside the grid count as blocked.
  bool blocked(int x, int y) const noexcept {
    return !inside(x, y) || cells_[std::size_t(y) * width_ + x] != 0;
  }
  /// Whether cell (x, y) is on the grid and passable.
  bool passable(int x, int y) const noexcept { return !blocked(x, y); }
  /// Marks cell (x, y) blocked or passable. Throws std::out_of_range outside the grid.
  void setBlocked(int x, int y, bool blocked = true);
  /// Number of passable cells.
  std::size_t numPassable() const noexcept;

  /// Map name (by convention the file name without extension); may be empty.
  const std::string& name() const noexcept { return name_; }
  /// Sets the map name.
  void setName(std::string name) { name_ = std::move(name); }

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> cells_;
  std::string name_;
};

}  // namespace mrmp
