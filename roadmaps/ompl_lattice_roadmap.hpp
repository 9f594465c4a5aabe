#pragma once
/// \file
/// A lattice roadmap in R2 whose validity checks go through OMPL.
///
/// Builds the roadmap of a regular axis-aligned lattice of points, deciding point and edge
/// validity through an OMPL SpaceInformation (RealVectorStateSpace(2) with a state validity
/// checker that calls the caller's predicate), with the rules of the hybrid grid roadmap
/// (roadmaps/hybrid_grid_roadmap.hpp, the founding study's representation):
/// - a lattice point is a vertex when it is valid and has at least one edge;
/// - an edge joins two neighbouring valid points (4-neighbours, plus diagonals when
///   LatticeRoadmapParams::eight_connected) when the midpoint interpolated by the OMPL state
///   space is valid and, if a MotionValidity is given, the whole motion is valid;
/// - every edge lasts one timestep (diagonals too); waits are implicit.
/// Guarantees: vertices are numbered row-major (y, then x), the roadmap carries LatticeInfo and
/// per-vertex lattice coordinates, and the result is deterministic. With the hybrid grid
/// roadmap's footprint rule as the predicate, the result equals buildHybridGridRoadmap's.
/// OMPL's console output is silenced while building and the previous OMPL log level restored
/// (OMPL's level is process-wide: builds running concurrently in several threads may leave it
/// silenced).

#include "mrmp/roadmap.hpp"
#include "mrmp/termination.hpp"
#include "mrmp/roadmaps/build_budget.hpp"
#include "mrmp/roadmaps/roadmap_builder_types.hpp"

namespace mrmp {

/// Shape of the lattice: point (ix, iy) sits at (origin_x + ix * spacing, origin_y + iy * spacing).
struct LatticeRoadmapParams {
  int points_x = 0;              ///< lattice points along x (>= 1)
  int points_y = 0;              ///< lattice points along y (>= 1)
  double origin_x = 0.0;         ///< world x of column 0
  double origin_y = 0.0;         ///< world y of row 0
  double spacing = 1.0;          ///< distance between neighbouring points (> 0)
  bool eight_connected = false;  ///< also join diagonal neighbours
  BuildBudget budget;            ///< lattice points against max_vertices, checked up front
  /// Checked every lattice row when not null; when it says stop, the build throws Interrupted.
  const Termination* termination = nullptr;
};

/// Builds the lattice roadmap described above. `motion_valid` may be null: then an edge is
/// decided by its endpoints and midpoint alone. Each motion is checked once, from the point
/// earlier in row-major order. Throws InputError for a bad lattice shape or an empty predicate,
/// BudgetError (before building) for more lattice points than `params.budget.max_vertices`,
/// and Interrupted when `params.termination` says stop.
Roadmap buildOmplLatticeRoadmap(const LatticeRoadmapParams& params, const StateValidity& valid,
                                const MotionValidity* motion_valid);

}  // namespace mrmp
