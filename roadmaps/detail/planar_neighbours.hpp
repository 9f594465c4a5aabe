#pragma once

#include "mrmp/roadmaps/roadmap_builder_types.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace mrmp::detail {

/// Exact k-nearest-neighbour queries over points added one at a time, with ties broken by the
/// smaller id, so the answer never depends on anything but the points (OMPL's default structure
/// picks its pivots with a process-seeded generator, which reorders neighbours at equal distance).
///
/// Points are bucketed by (x, y) in square cells; a query visits rings of cells around its own
/// until the k-th best distance is below the nearest a point of the next ring can be. That bound
/// needs the distance to be at least the planar distance of (x, y), which holds for OMPL's R^2
/// and SE(2) metrics (SE(2) adds a weighted yaw term).
class PlanarNeighbours {
 public:
  /// `expected` points are spread over `bounds`; cells hold about four of them.
  PlanarNeighbours(const ConfigBounds& bounds, std::size_t expected) : bounds_(bounds) {
    const double w = bounds.max_x - bounds.min_x, h = bounds.max_y - bounds.min_y;
    const double per_cell = 4.0;
    cell_ = std::sqrt(w * h * per_cell / double(std::max<std::size_t>(expected, 1)));
    if (!(cell_ > 0.0) || !std::isfinite(cell_)) cell_ = std::max(w, h);
    cols_ = std::max(1, int(std::min(std::ceil(w / cell_), 4096.0)));
    rows_ = std::max(1, int(std::min(std::ceil(h / cell_), 4096.0)));
    cell_w_ = w / cols_;
    cell_h_ = h / rows_;
    cells_.resize(std::size_t(cols_) * std::size_t(rows_));
  }

  void add(std::uint32_t id, double x, double y) { cells_[cellOf(x, y)].push_back(id); }

  /// The (at most) k ids nearest to (x, y) by `distance(id)`, nearest first, ties by smaller id.
  template <class Distance>
  void nearest(double x, double y, std::size_t k, const Distance& distance,
               std::vector<std::uint32_t>& out) {
    best_.clear();
    out.clear();
    if (k == 0) return;
    const int cx = column(x), cy = row(y);
    const double step = std::min(cell_w_, cell_h_);
    const int rings = std::max(std::max(cx, cols_ - 1 - cx), std::max(cy, rows_ - 1 - cy));
    for (int r = 0; r <= rings; ++r) {
      for (int j = cy - r; j <= cy + r; ++j) {
        if (j < 0 || j >= rows_) continue;
        const bool edge_row = j == cy - r || j == cy + r;
        for (int i = cx - r; i <= cx + r; i += (edge_row || r == 0) ? 1 : 2 * r) {
          if (i >= 0 && i < cols_) visit(cells_[std::size_t(j) * cols_ + i], k, distance);
        }
      }
      // Points of ring r + 1 are at least r cells away along one axis.
      if (best_.size() == k && best_.front().first < double(r) * step * (1.0 - 1e-12)) break;
    }
    std::sort_heap(best_.begin(), best_.end());
    for (const auto& [d, id] : best_) out.push_back(id);
  }

 private:
  template <class Distance>
  void visit(const std::vector<std::uint32_t>& cell, std::size_t k, const Distance& distance) {
    for (const std::uint32_t id : cell) {
      const std::pair<double, std::uint32_t> entry{distance(id), id};
      if (best_.size() < k) {
        best_.push_back(entry);
        std::push_heap(best_.begin(), best_.end());
      } else if (entry < best_.front()) {
        std::pop_heap(best_.begin(), best_.end());
        best_.back() = entry;
        std::push_heap(best_.begin(), best_.end());
      }
    }
  }

  int column(double x) const {
    return std::clamp(int(std::floor((x - bounds_.min_x) / cell_w_)), 0, cols_ - 1);
  }
  int row(double y) const {
    return std::clamp(int(std::floor((y - bounds_.min_y) / cell_h_)), 0, rows_ - 1);
  }
  std::size_t cellOf(double x, double y) const {
    return std::size_t(row(y)) * std::size_t(cols_) + std::size_t(column(x));
  }

  ConfigBounds bounds_;
  double cell_ = 1.0, cell_w_ = 1.0, cell_h_ = 1.0;
  int cols_ = 1, rows_ = 1;
  std::vector<std::vector<std::uint32_t>> cells_;
  std::vector<std::pair<double, std::uint32_t>> best_;  // max-heap of the k best so far
};

}  // namespace mrmp::detail
