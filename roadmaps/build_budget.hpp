#pragma once
/// \file
/// Size budgets of roadmap and conflict-table builds: a predicted size over the budget is an
/// error before anything is allocated, instead of minutes of allocation and an out-of-memory kill.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>

#include "mrmp/error.hpp"

namespace mrmp {

/// Upper bounds on the size of what a build may allocate. Builders predict the size from their
/// inputs (map size and resolution, PRM vertices and k, lattice spacing and bounds, roadmap
/// places) and throw BudgetError before building when the prediction is over the budget.
struct BuildBudget {
  /// The default vertex budget. A hybrid grid roadmap takes about 125 bytes per vertex at its
  /// peak while it is built (60 bytes once built), so 20,000,000 vertices are about 2.5 GB and
  /// half a minute of building on one core.
  static constexpr std::size_t kDefaultMaxVertices = 20'000'000;
  /// Edges allowed per vertex of the budget.
  static constexpr std::size_t kEdgesPerVertex = 10;

  /// Roadmap vertices, summed over the robot types; also the places (vertices and edge
  /// timesteps) a conflict table indexes.
  std::size_t max_vertices = kDefaultMaxVertices;
  /// Roadmap edges (undirected), summed over the robot types; also the lattice points a grid
  /// roadmap build visits.
  std::size_t max_edges = kEdgesPerVertex * kDefaultMaxVertices;

  /// The budget of `vertices` vertices and kEdgesPerVertex times as many edges.
  static BuildBudget forVertices(std::size_t vertices) noexcept {
    BuildBudget b;
    b.max_vertices = vertices;
    b.max_edges = vertices > std::numeric_limits<std::size_t>::max() / kEdgesPerVertex
                      ? std::numeric_limits<std::size_t>::max()
                      : vertices * kEdgesPerVertex;
    return b;
  }
};

/// A build whose predicted size is over its BuildBudget. The message says what would have been
/// built and the budget it exceeds.
class BudgetError : public InputError {
 public:
  using InputError::InputError;
};

/// a * b, or the largest std::uint64_t when the product does not fit.
inline std::uint64_t saturatingMultiply(std::uint64_t a, std::uint64_t b) noexcept {
  if (a != 0 && b > std::numeric_limits<std::uint64_t>::max() / a) {
    return std::numeric_limits<std::uint64_t>::max();
  }
  return a * b;
}

/// `n` in decimal with thousands separators: "268,435,456".
inline std::string groupThousands(std::uint64_t n) {
  const std::string digits = std::to_string(n);
  std::string out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

/// A predicted count for a message: "about 268,435,456", or "more than 18,446,744,073,709,551,614"
/// for the largest std::uint64_t (a saturated product).
inline std::string aboutCount(std::uint64_t n) {
  if (n == std::numeric_limits<std::uint64_t>::max()) return "more than " + groupThousands(n - 1);
  return "about " + groupThousands(n);
}

}  // namespace mrmp
