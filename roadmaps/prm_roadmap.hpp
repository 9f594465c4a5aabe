#pragma once
/// \file
/// Probabilistic roadmaps (PRM and PRM*) built with OMPL, as mrmp::Roadmap.
///
/// Builds an undirected roadmap of valid configurations in R2 or SE2 joined by valid straight
/// motions, the multi-query roadmap of PRM (L. E. Kavraki, P. Svestka, J.-C. Latombe and
/// M. H. Overmars, "Probabilistic roadmaps for path planning in high-dimensional configuration
/// spaces", IEEE Trans. Robotics and Automation 12(4), 1996) or, with PrmParams::star, of PRM*
/// (S. Karaman and E. Frazzoli, "Sampling-based algorithms for optimal motion planning",
/// IJRR 30(7), 2011), using ompl::geometric::PRM / PRMstar and only their growth step (uniform
/// sampling plus connection to nearest neighbours; no random-walk expansion).
///
/// Guarantees:
/// - exactly PrmParams::vertices vertices, every one valid for the StateValidity predicate;
/// - every edge {u, v} was accepted by the MotionValidity predicate (called once, u -> v with u
///   the older milestone) and lasts edgeDuration(u, v) timesteps;
/// - deterministic: the same inputs and seed give the same roadmap in any process, whatever
///   OMPL's global random seed (samples come from a std::mt19937_64 seeded with PrmParams::seed,
///   and each new milestone's neighbours are its exact k nearest earlier milestones in OMPL's
///   metric, ties to the older one, from an index of our own rather than OMPL's default one,
///   whose randomly seeded pivots reorder neighbours at equal distances);
/// - vertices that got no edge are kept (a start or goal may be connected to them later);
/// - OMPL's console output is silenced while building and the previous OMPL log level restored
///   (OMPL's level is process-wide: builds running concurrently in several threads may leave it
///   silenced).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "mrmp/roadmap.hpp"
#include "mrmp/roadmaps/build_budget.hpp"
#include "mrmp/roadmaps/roadmap_builder_types.hpp"
#include "mrmp/termination.hpp"

namespace mrmp {

/// Parameters of a PRM / PRM* roadmap.
struct PrmParams {
  std::size_t vertices = 200;  ///< number of vertices (milestones) of the roadmap
  bool star = false;           ///< PRM* (k = ceil(e (1 + 1/d) log n) neighbours) instead of PRM
  unsigned k = 10;             ///< PRM: nearest neighbours each new milestone tries (>= 1)
  double max_edge_length = 0;  ///< 0: no limit; else skip candidate edges longer than this
                               ///< (translation length in x, y)
  std::uint64_t seed = 1;      ///< seed of the sampler
  double time_limit_s = 60;    ///< wall-clock budget; InputError when exceeded
  BuildBudget budget;          ///< vertices and vertices * k (PRM*: its k), checked up front
  /// Checked before every new milestone when not null; when it says stop, the build throws
  /// Interrupted.
  const Termination* termination = nullptr;
};

/// Builds a PRM (or PRM*) roadmap with `params.vertices` vertices in `space`, sampling x, y
/// uniformly in `bounds` (and yaw in [-pi, pi) for SE2). Nearest neighbours use OMPL's metric:
/// Euclidean for R2; for SE2 translation plus 0.5 |shortest yaw change| (OMPL's SE2 weights).
/// Throws InputError for bad parameters or bounds, empty predicates, BudgetError (before
/// sampling) for a roadmap over `params.budget`, and InputError when the time limit
/// passes before the roadmap has all its vertices (the message says how many were reached);
/// throws Interrupted when `params.termination` says stop first.
Roadmap buildPrmRoadmap(ConfigSpace space, const ConfigBounds& bounds,
                        const StateValidity& state_valid, const MotionValidity& motion_valid,
                        const PrmParams& params, const EdgeTiming& timing);

/// As buildPrmRoadmap, but the configurations in `required` (starts and goals) become vertices
/// 0..m-1 in that order before any sample: each is connected, like any milestone, to its nearest
/// earlier milestones by valid motions, and later samples connect to it in turn. `vertices`
/// counts them too. SE2 yaws are normalised to [-pi, pi). Throws InputError naming the index of
/// a required configuration of the wrong size, outside `bounds` or invalid, and when
/// `params.vertices` is smaller than `required.size()`.
Roadmap buildPrmRoadmapWith(ConfigSpace space, const ConfigBounds& bounds,
                            const StateValidity& state_valid, const MotionValidity& motion_valid,
                            const PrmParams& params, const EdgeTiming& timing,
                            const std::vector<std::vector<double>>& required);

}  // namespace mrmp
