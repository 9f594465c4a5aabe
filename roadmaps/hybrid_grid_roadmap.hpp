#pragma once
/// \file
/// The hybrid grid roadmap of a grid map at resolution r (the founding study's representation).

#include <cstddef>
#include <functional>
#include <memory>

#include "mrmp/grid_map.hpp"
#include "mrmp/roadmap.hpp"
#include "mrmp/termination.hpp"

namespace mrmp {

/// Parameters of the hybrid grid roadmap.
struct HybridGridParams {
  int resolution = 1;      ///< lattice points per cell along each axis (>= 1)
  double footprint = 0.5;  ///< side of the square robot footprint, in cells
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
/// map). Throws InputError for a resolution < 1 or a footprint that is not a multiple of 0.001,
/// and Interrupted when `params.termination` says stop.
HybridGridRoadmap buildHybridGridRoadmap(const GridMap& map, const HybridGridParams& params);

/// The same roadmap, deciding every footprint with `is_free` (for checking the exact path
/// against another collision checker, or other robot shapes).
HybridGridRoadmap buildHybridGridRoadmap(const GridMap& map, const HybridGridParams& params,
                                         const FootprintFree& is_free);

}  // namespace mrmp
