#pragma once
/// \file
/// The conflict model of arbitrary roadmaps (PRMs, heterogeneous teams, multi-timestep edges) as
/// precomputed conflict tables.

#include <memory>
#include <vector>

#include "mrmp/conflict_checker.hpp"
#include "mrmp/envs/robot_body.hpp"
#include "mrmp/geometric_model.hpp"
#include "mrmp/instance.hpp"
#include "mrmp/roadmaps/build_budget.hpp"
#include "mrmp/termination.hpp"

namespace mrmp {

namespace detail {
struct RoadmapPlaces;
struct ConflictTable;
}  // namespace detail

/// How RoadmapConflictChecker builds its tables. The tables do not depend on these.
struct RoadmapConflictOptions {
  /// Threads for the geometric tests (0: std::thread::hardware_concurrency()).
  unsigned threads = 0;
};

/// ConflictChecker for any roadmaps: each agent has its roadmap and robot body, agents of the
/// same (roadmap, body) pair form a robot type.
///
/// A roadmap's places are its vertices, the interior points of its edges at integer timesteps
/// (for edges longer than one timestep) and its motions over one timestep (waits and edge
/// sub-steps). For every pair of robot types the constructor finds, with a uniform-grid
/// broadphase on bounding discs and the robots' geometry (FCL through RobotBody) as the exact
/// test, which places of one conflict with which places of the other: states by overlap,
/// motions by overlap at their midpoints (EdgeCheck::Midpoint) or by a conservative continuous
/// test of the two synchronised motions (EdgeCheck::Swept). Before the FCL test, pairs whose
/// planar outlines provably stay apart are dropped (surelyApart, sweptSurelyApart): the tables
/// are exactly those of the FCL tests alone. The tests run on several threads. Queries then are
/// lookups in sorted tables. Construction cost grows with the number of places and their density.
/// (roadmap_conflict_places.hpp, roadmap_conflict_pairs.hpp and roadmap_conflict_tables.hpp hold
/// the parts of the construction.)
class RoadmapConflictChecker : public ConflictChecker {
 public:
  /// `bodies[a]` is agent a's robot body. Throws InputError for a missing roadmap or body,
  /// BudgetError (before building the tables) when the places of all robot types (states and
  /// motions: each vertex twice, each edge its duration twice) are over `budget.max_vertices`,
  /// and Interrupted when `termination` (may be null; checked every few thousand places and every
  /// table row) says stop.
  RoadmapConflictChecker(const Instance& instance,
                         std::vector<std::shared_ptr<const RobotBody>> bodies,
                         EdgeCheck edge_check = EdgeCheck::Midpoint,
                         const Termination* termination = nullptr,
                         const BuildBudget& budget = BuildBudget{},
                         const RoadmapConflictOptions& options = RoadmapConflictOptions{});
  ~RoadmapConflictChecker() override;

  std::optional<Conflict> firstConflict(const Solution& solution) const override;
  void conflictsWith(const Solution& solution, AgentId a, const Path& path_a,
                     std::vector<Conflict>& out) const override;
  bool pathsConflict(AgentId a, const Path& pa, AgentId b, const Path& pb) const override;
  void conflictingStates(AgentId self, const Place& place, AgentId other,
                         std::vector<Place>& out) const override;
  void conflictingMotions(AgentId self, const Place& motion, AgentId other,
                          std::vector<Place>& out) const override;
  std::uint32_t robotType(AgentId a) const override { return std::uint32_t(type_of_[a]); }

  /// Number of robot types.
  int numTypes() const noexcept { return int(types_.size()); }
  /// Total number of (place, place) conflict entries stored.
  std::size_t tableEntries() const noexcept;

 private:
  const detail::ConflictTable& table(AgentId a, AgentId b) const;
  bool statesHit(AgentId a, const Place& x, AgentId b, const Place& y) const;
  bool motionsHit(AgentId a, const Place& x, AgentId b, const Place& y) const;

  std::vector<std::unique_ptr<detail::RoadmapPlaces>> types_;
  std::vector<int> type_of_;
  std::vector<std::unique_ptr<detail::ConflictTable>> tables_;  // types^2, by (type a, type b)
};

}  // namespace mrmp
