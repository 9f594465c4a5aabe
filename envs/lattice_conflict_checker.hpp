#pragma once
/// \file
/// The conflict model of lattice roadmaps as translation-invariant stencils.

#include <memory>
#include <vector>

#include "mrmp/envs/robot_body.hpp"
#include "mrmp/conflict_checker.hpp"
#include "mrmp/geometric_model.hpp"
#include "mrmp/instance.hpp"
#include "mrmp/termination.hpp"

namespace mrmp {

/// ConflictChecker for teams on one lattice roadmap (e.g. the hybrid grid roadmap) with unit
/// edge durations and moves to the 8 neighbouring lattice points at most.
///
/// Because the robots do not rotate and the lattice is regular, whether two places conflict
/// depends only on their offset (and, for swept checks, the two move directions). The
/// constructor computes these stencils once from the robots' geometry (FCL through RobotBody):
/// - vertex stencil: lattice offsets at which two footprints overlap;
/// - motion stencil: offsets of two edge (or wait) midpoints at which the footprints placed at
///   those midpoints overlap (EdgeCheck::Midpoint), or, per pair of move directions, at which
///   the two moves overlap at a common instant (EdgeCheck::Swept).
/// Queries are table lookups; memory does not grow with the roadmap.
class LatticeConflictChecker : public ConflictChecker {
 public:
  /// `bodies[a]` is agent a's robot type (agents may share one). All agents must use the same
  /// lattice roadmap. Throws InputError otherwise, and Interrupted when `termination` (may be
  /// null; checked every 65536 edges and at every stencil offset) says stop.
  LatticeConflictChecker(const Instance& instance,
                         std::vector<std::shared_ptr<const RobotBody>> bodies,
                         EdgeCheck edge_check = EdgeCheck::Midpoint,
                         const Termination* termination = nullptr);
  ~LatticeConflictChecker() override;

  std::optional<Conflict> firstConflict(const Solution& solution) const override;
  void conflictsWith(const Solution& solution, AgentId a, const Path& path_a,
                     std::vector<Conflict>& out) const override;
  bool pathsConflict(AgentId a, const Path& pa, AgentId b, const Path& pb) const override;
  void conflictingStates(AgentId self, const Place& place, AgentId other,
                         std::vector<Place>& out) const override;
  void conflictingMotions(AgentId self, const Place& motion, AgentId other,
                          std::vector<Place>& out) const override;
  std::uint32_t robotType(AgentId a) const override { return std::uint32_t(type_of_[a]); }

  /// Number of lattice offsets (of a vertex, relative to a vertex) at which agents a and b
  /// conflict; 1 means "only the same vertex".
  int vertexStencilSize(AgentId a, AgentId b) const;

 private:
  struct Stencils;
  struct Occupancy {
    int hx, hy, dir;
  };
  const Stencils& stencils(AgentId a, AgentId b) const;
  Occupancy stateOf(const Path& p, Timestep t) const noexcept;
  Occupancy motionOf(const Path& p, Timestep t) const noexcept;
  bool statesConflict(AgentId a, const Occupancy& x, AgentId b, const Occupancy& y) const noexcept;
  bool motionsConflict(AgentId a, const Occupancy& x, AgentId b, const Occupancy& y) const noexcept;
  // The earliest conflict of agents lo < hi on paths plo and phi.
  std::optional<Conflict> pairConflict(AgentId lo, const Path& plo, AgentId hi,
                                       const Path& phi) const;

  const Roadmap* roadmap_ = nullptr;
  EdgeCheck edge_check_;
  std::vector<int> type_of_;  // agent -> robot type index
  int num_types_ = 0;
  std::vector<std::unique_ptr<Stencils>> pairs_;  // num_types_^2, by (type a, type b)
};

}  // namespace mrmp
