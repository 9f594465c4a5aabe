#pragma once
/// \file
/// Pair culling for RoadmapConflictChecker's tables (internal): a uniform-grid broadphase on
/// bounding discs, and the test of one pair of places of two robot types, which drops pairs that
/// provably stay apart (closest approach of the centres, planar outlines, the state table for a
/// motion's ends) before the robots' geometry decides. The answers are exactly those of the
/// geometry alone.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "mrmp/envs/roadmap_conflict_places.hpp"
#include "mrmp/envs/roadmap_conflict_tables.hpp"
#include "mrmp/geometry/swept.hpp"

namespace mrmp::detail {

/// Uniform grid over a list of discs, for the discs of the list that overlap a given disc.
class DiscGrid {
 public:
  /// Cells fit the largest disc of both lists, so overlapping discs are in neighbouring cells.
  DiscGrid(const std::vector<Disc>& as, const std::vector<Disc>& bs) : bs_(bs) {
    for (const Disc& d : as) cell_ = std::max(cell_, 2 * d.r);
    for (const Disc& d : bs) cell_ = std::max(cell_, 2 * d.r);
    for (std::uint32_t j = 0; j < bs.size(); ++j) cells_[key(bs[j].x, bs[j].y)].push_back(j);
  }

  /// Calls f(j) for every disc j of the list that overlaps (or touches) `a`.
  template <class F>
  void forOverlapping(const Disc& a, F&& f) const {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const auto it = cells_.find(key(a.x + dx * cell_, a.y + dy * cell_));
        if (it == cells_.end()) continue;
        for (std::uint32_t j : it->second) {
          const Disc& b = bs_[j];
          const double reach = a.r + b.r;
          if ((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) <= reach * reach) f(j);
        }
      }
    }
  }

 private:
  std::uint64_t key(double x, double y) const {
    const auto ix = std::int64_t(std::floor(x / cell_)), iy = std::int64_t(std::floor(y / cell_));
    return (std::uint64_t(ix) << 32) ^ std::uint64_t(std::uint32_t(iy));
  }

  const std::vector<Disc>& bs_;
  double cell_ = 1e-9;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells_;
};

/// Two robot types with what the tests of their places need, prepared once.
struct TypePair {
  /// For types a and b (the same object for one type with itself).
  TypePair(const RoadmapPlaces& a, const RoadmapPlaces& b, EdgeCheck edge_check);

  const RoadmapPlaces& a;
  const RoadmapPlaces& b;
  const RigidBody& body_a;  ///< the bodies for robot-robot tests
  const RigidBody& body_b;
  PlanarOutline outline_a, outline_b;
  double reach;  ///< sum of the robots' radii
  bool same;     ///< one type with itself
  EdgeCheck edge_check;
};

/// Whether state i of type a and state j of type b conflict.
bool statesCollide(const TypePair& p, std::uint32_t i, std::uint32_t j);

/// Whether motion i of type a and motion j of type b conflict. `states` is the finished state
/// table of (a, b) (motions that collide at their start or end are looked up there).
bool motionsCollide(const TypePair& p, std::uint32_t i, std::uint32_t j,
                    const ConflictTable& states);

}  // namespace mrmp::detail
