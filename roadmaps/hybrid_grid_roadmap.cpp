#include "mrmp/roadmaps/hybrid_grid_roadmap.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "mrmp/error.hpp"

namespace mrmp {
namespace {

// Exact clearance of square footprints. Coordinates are integers in units of 1/(2 r D) cell,
// D = 1000, so that lattice points (0.5 + i/r), edge midpoints and footprint half-sides
// (side/2, a multiple of 0.0005) are all integers. Half-lattice index j (even: lattice point
// j/2, odd: midpoint) sits at r D + D j.
class ExactFootprint {
 public:
  ExactFootprint(const GridMap& map, int r, double side) : map_(map) {
    constexpr std::int64_t kD = 1000;
    const double half_units = side * r * kD;  // (side / 2) * 2 r D
    half_ = std::llround(half_units);
    if (half_ <= 0 || std::abs(half_units - double(half_)) > 1e-6) {
      throw InputError("footprint side " + std::to_string(side) +
                       " is not a positive multiple of 0.001 cell");
    }
    cell_ = 2 * r * kD;
    base_ = r * kD;
    step_ = kD;
    const int w = map.width(), h = map.height();
    prefix_.assign(std::size_t(w + 1) * (h + 1), 0);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        prefix_[idx(x + 1, y + 1)] = prefix_[idx(x, y + 1)] + prefix_[idx(x + 1, y)] -
                                     prefix_[idx(x, y)] + (map.blocked(x, y) ? 1 : 0);
      }
    }
    xs_ = ranges(2 * (w - 1) * r + 1);
    ys_ = ranges(2 * (h - 1) * r + 1);
  }

  // Whether the footprint at half-lattice point (jx, jy) is clear.
  bool free(int jx, int jy) const {
    const Range& rx = xs_[jx];
    const Range& ry = ys_[jy];
    if (rx.lo < 0 || ry.lo < 0 || rx.hi >= map_.width() || ry.hi >= map_.height()) return false;
    return blockedIn(rx.lo, ry.lo, rx.hi, ry.hi) == 0;
  }

 private:
  struct Range {
    int lo, hi;  // cells whose closed square meets the footprint's closed extent
  };

  static std::int64_t floorDiv(std::int64_t a, std::int64_t b) {
    return a >= 0 ? a / b : -((-a + b - 1) / b);
  }

  std::vector<Range> ranges(int count) const {
    std::vector<Range> out(count);
    for (int j = 0; j < count; ++j) {
      const std::int64_t p = base_ + step_ * j;
      // Cell c = [c * cell, (c+1) * cell] meets [p - half, p + half] iff
      // c * cell <= p + half and (c + 1) * cell >= p - half.
      const std::int64_t hi = floorDiv(p + half_, cell_);
      const std::int64_t lo = -floorDiv(-(p - half_), cell_) - 1;  // ceil((p-half)/cell) - 1
      out[j] = Range{int(lo), int(hi)};
    }
    return out;
  }

  std::size_t idx(int x, int y) const { return std::size_t(y) * (map_.width() + 1) + x; }

  int blockedIn(int x0, int y0, int x1, int y1) const {
    return prefix_[idx(x1 + 1, y1 + 1)] - prefix_[idx(x0, y1 + 1)] - prefix_[idx(x1 + 1, y0)] +
           prefix_[idx(x0, y0)];
  }

  const GridMap& map_;
  std::int64_t half_ = 0, cell_ = 0, base_ = 0, step_ = 0;
  std::vector<int> prefix_;
  std::vector<Range> xs_, ys_;
};

// Builds the roadmap row by row, holding only three lattice rows of flags at a time.
template <class Free>
HybridGridRoadmap build(const GridMap& map, int r, const Free& free,
                        const Termination* termination) {
  const int lw = (map.width() - 1) * r + 1;
  const int lh = (map.height() - 1) * r + 1;
  LatticeInfo info;
  info.width = lw;
  info.height = lh;
  info.origin_x = 0.5;
  info.origin_y = 0.5;
  info.spacing = 1.0 / r;
  RoadmapBuilder builder(ConfigSpace::R2);
  builder.setLattice(info);
  // Room for every lattice point and its two forward edges: address space only until used, and
  // no reallocation copies (seconds on large maps) between two termination checks.
  builder.reserve(std::size_t(lw) * lh, 2 * std::size_t(lw) * lh);

  // Row state: point clear; horizontal edge ix -> ix+1 clear; vertical edge iy -> iy+1 clear.
  auto point_row = [&](int iy, std::vector<std::uint8_t>& out) {
    out.assign(lw, 0);
    if (iy < 0 || iy >= lh) return;
    for (int ix = 0; ix < lw; ++ix) out[ix] = free(2 * ix, 2 * iy) ? 1 : 0;
  };
  auto horizontal_row = [&](int iy, const std::vector<std::uint8_t>& pts,
                            std::vector<std::uint8_t>& out) {
    out.assign(lw, 0);
    for (int ix = 0; ix + 1 < lw; ++ix) {
      out[ix] = pts[ix] && pts[ix + 1] && free(2 * ix + 1, 2 * iy) ? 1 : 0;
    }
  };
  auto vertical_row = [&](int iy, const std::vector<std::uint8_t>& pts,
                          const std::vector<std::uint8_t>& below, std::vector<std::uint8_t>& out) {
    out.assign(lw, 0);
    if (iy + 1 >= lh) return;
    for (int ix = 0; ix < lw; ++ix) {
      out[ix] = pts[ix] && below[ix] && free(2 * ix, 2 * iy + 1) ? 1 : 0;
    }
  };

  std::vector<std::uint8_t> pts_cur, pts_next, horiz, vert_up(lw, 0), vert_down;
  std::vector<VertexId> ids_prev(lw, kNoVertex), ids_cur(lw, kNoVertex);
  point_row(0, pts_cur);
  double config[2];
  for (int iy = 0; iy < lh; ++iy) {
    throwIfStopped(termination, "hybrid grid roadmap");
    point_row(iy + 1, pts_next);
    horizontal_row(iy, pts_cur, horiz);
    vertical_row(iy, pts_cur, pts_next, vert_down);
    for (int ix = 0; ix < lw; ++ix) {
      const bool has_edge = horiz[ix] || (ix > 0 && horiz[ix - 1]) || vert_up[ix] || vert_down[ix];
      if (!pts_cur[ix] || !has_edge) {
        ids_cur[ix] = kNoVertex;
        continue;
      }
      config[0] = 0.5 + double(ix) / r;
      config[1] = 0.5 + double(iy) / r;
      ids_cur[ix] = builder.addLatticeVertex(ix, iy, config);
    }
    for (int ix = 0; ix < lw; ++ix) {
      if (ix + 1 < lw && horiz[ix]) builder.addEdge(ids_cur[ix], ids_cur[ix + 1]);
      if (vert_up[ix]) builder.addEdge(ids_prev[ix], ids_cur[ix]);
    }
    std::swap(ids_prev, ids_cur);
    std::swap(pts_cur, pts_next);
    std::swap(vert_up, vert_down);
  }

  HybridGridRoadmap out;
  out.resolution = r;
  out.lattice_points = std::size_t(lw) * lh;
  out.roadmap = std::make_shared<const Roadmap>(std::move(builder).build(termination));
  return out;
}

void checkParams(const GridMap& map, const HybridGridParams& params) {
  if (params.resolution < 1) {
    throw InputError("resolution must be at least 1, got " + std::to_string(params.resolution));
  }
  if (map.width() < 1 || map.height() < 1) throw InputError("empty map");
  if (!(params.footprint > 0)) throw InputError("footprint side must be positive");
  // Sizes in 64 bits, saturating: a huge resolution must not wrap around to a small budget.
  const std::string r = std::to_string(params.resolution);
  const std::uint64_t vertices = estimateHybridGridVertices(map, params.resolution);
  if (vertices > params.budget.max_vertices) {
    throw BudgetError("resolution " + r + " gives " + aboutCount(vertices) +
                      " roadmap vertices, over the budget of " +
                      groupThousands(params.budget.max_vertices));
  }
  // The build visits every lattice point, free or not: a mostly blocked map costs more time
  // than its vertices suggest.
  const auto side = [&](int cells) {
    const std::uint64_t steps =
        saturatingMultiply(std::uint64_t(cells - 1), std::uint64_t(params.resolution));
    return steps == std::numeric_limits<std::uint64_t>::max() ? steps : steps + 1;
  };
  const std::uint64_t points = saturatingMultiply(side(map.width()), side(map.height()));
  if (points > params.budget.max_edges) {
    throw BudgetError("resolution " + r + " visits " + aboutCount(points) +
                      " lattice points, over the budget of " +
                      groupThousands(params.budget.max_edges) + " lattice points (" +
                      std::to_string(BuildBudget::kEdgesPerVertex) + " per vertex of the budget)");
  }
  // Half-lattice indices (2 per lattice step) are ints.
  const std::uint64_t longest = std::max(side(map.width()), side(map.height()));
  if (longest > std::uint64_t(std::numeric_limits<int>::max() / 2)) {
    throw InputError("resolution " + r + " is too large for a " + std::to_string(map.width()) +
                     " x " + std::to_string(map.height()) + " map");
  }
}

}  // namespace

std::uint64_t estimateHybridGridVertices(const GridMap& map, int resolution) {
  const auto r = std::uint64_t(std::max(resolution, 0));
  return saturatingMultiply(std::uint64_t(map.numPassable()), saturatingMultiply(r, r));
}

HybridGridRoadmap buildHybridGridRoadmap(const GridMap& map, const HybridGridParams& params) {
  checkParams(map, params);
  const ExactFootprint exact(map, params.resolution, params.footprint);
  return build(
      map, params.resolution, [&](int jx, int jy) { return exact.free(jx, jy); },
      params.termination);
}

HybridGridRoadmap buildHybridGridRoadmap(const GridMap& map, const HybridGridParams& params,
                                         const FootprintFree& is_free) {
  checkParams(map, params);
  const double r = params.resolution;
  return build(
      map, params.resolution,
      [&](int jx, int jy) { return is_free(0.5 + jx / (2.0 * r), 0.5 + jy / (2.0 * r)); },
      params.termination);
}

}  // namespace mrmp
