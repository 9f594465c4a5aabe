#pragma once
/// \file
/// The conflict tables of RoadmapConflictChecker (internal): for one ordered pair of robot
/// types, which states of the first conflict with which states of the second, and which motions
/// with which motions, as compressed sorted rows; and how they are built.

#include <algorithm>
#include <cstdint>
#include <vector>

#include "mrmp/envs/roadmap_conflict_places.hpp"

namespace mrmp::detail {

/// Conflicts of one ordered pair of types, as compressed sorted rows.
struct ConflictTable {
  std::vector<std::uint32_t> state_offsets, state_hits;
  std::vector<std::uint32_t> motion_offsets, motion_hits;

  /// Whether row `row` of (offsets, hits) holds `col`.
  static bool contains(const std::vector<std::uint32_t>& offsets,
                       const std::vector<std::uint32_t>& hits, std::uint32_t row,
                       std::uint32_t col) {
    const auto first = hits.begin() + offsets[row];
    const auto last = hits.begin() + offsets[row + 1];
    return std::binary_search(first, last, col);
  }
};

/// Builds the table of types (a, b) into `ab` and, when they are different types, its transpose
/// into `ba`: every pair of places whose bounding discs overlap is tested (culled by planar
/// outlines, decided by the robots' geometry), on up to `threads` threads. Throws Interrupted
/// when `termination` (may be null; checked every few rows) says stop.
void buildConflictTables(const RoadmapPlaces& a, const RoadmapPlaces& b, EdgeCheck edge_check,
                         unsigned threads, const Termination* termination, ConflictTable& ab,
                         ConflictTable& ba);

}  // namespace mrmp::detail
