#pragma once
/// \file
/// The hybrid grid roadmap of a grid map at resolution r (the founding study's representation).

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>

#include "mrmp/grid_map.hpp"
#include "mrmp/roadmap.hpp"
#include "mrmp/termination.hpp"
#include "mrmp/roadmaps/build_budget.hpp"

namespace mrmp {

/// Parameters of the hybrid grid roadmap.
struct HybridGridParams {
  int resolution = 1;      ///< lattice points per cell along each axis (>= 1)
  double footprint = 0.5;  ///< side of the square robot footprint, in cells
  BuildBudget budget;      ///< checked against the predicted size before anything is built
  /// Checked every lattice row when not null; when it says stop, the build throws Interrupted.
  const Termination* termination = nullptr;
};

/// A hybrid grid roadmap with its lattice bookkeeping.
struct HybridGridRoadmap {
  std::shared_ptr<const Roadmap> roadmap;
  int resolution = 1;
  std::size_t lattice_points = 0;  ///< lattice points considered (free or not)

  /// The vertex at the centre of cell (x, y), or kNoVertex when the centre is not a vertex.
  VertexId cellVertex(int x, int y) const noexcept {
    return roadmap->latticeVertex(x * resolution, y * resolution);
  }
};

/// The predicted vertex count of the hybrid grid roadmap of `map` at `resolution` (>= 1):
/// passable cells times resolution^2, saturating at the largest std::uint64_t instead of
/// wrapping. Close to the real count on open maps; the footprint rule removes the points next to
/// obstacles.
std::uint64_t estimateHybridGridVertices(const GridMap& map, int resolution);

/// Predicate "is a footprint centred at world point (x, y) clear of obstacles (not even
/// touching)?".
using FootprintFree = std::function<bool(double x, double y)>;

/// Builds the hybrid grid roadmap of `map`:
/// - lattice points (0.5 + i/r, 0.5 + j/r) from the first cell centre to the last;
/// - a point is a vertex when the square footprint centred on it neither overlaps nor touches a
///   blocked cell (cells outside the map count as blocked);
/// - 4-neighbour edges of one timestep join adjacent vertices whose edge-midpoint footprint is
///   clear too; waits are implicit;
/// - points without any edge are dropped.
/// Vertices are numbered row-major; configurations are R2 world points (cell units, y down).
/// Uses exact integer arithmetic; memory is proportional to the number of vertices (plus the
/// map), time to the number of lattice points. Throws InputError for a resolution < 1, a
/// resolution whose lattice coordinates do not fit in an int or a footprint that is not a
/// multiple of 0.001; BudgetError, before building anything, when estimateHybridGridVertices is
/// over `params.budget.max_vertices` or the lattice points over `params.budget.max_edges`; and
/// Interrupted when `params.termination` says stop.
HybridGridRoadmap buildHybridGridRoadmap(const GridMap& map, const HybridGridParams& params);

/// The same roadmap, deciding every footprint with `is_free` (for checking the exact path
/// against another collision checker, or other robot shapes).
HybridGridRoadmap buildHybridGridRoadmap(const GridMap& map, const HybridGridParams& params,
                                         const FootprintFree& is_free);

}  // namespace mrmp
