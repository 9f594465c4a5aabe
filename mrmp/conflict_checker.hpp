#pragma once
/// \file
/// The conflict model as seen by solvers.

#include <cstdint>
#include <optional>
#include <vector>

#include "mrmp/conflict.hpp"
#include "mrmp/ids.hpp"
#include "mrmp/path.hpp"

namespace mrmp {

/// Decides when agents collide. Solvers see the geometry only through this interface.
///
/// A checker is built for one Instance (it knows each agent's roadmap) and precomputes, per pair
/// of roadmaps, which places conflict. The model is symmetric and an agent that has finished its
/// path stays at its last vertex. Implementations are immutable after construction, so one
/// checker may serve several threads.
class ConflictChecker {
 public:
  virtual ~ConflictChecker() = default;

  /// The earliest conflict of `solution` in the order of `earlier()`, or none.
  virtual std::optional<Conflict> firstConflict(const Solution& solution) const = 0;

  /// Every conflict between agent `a` on path `path_a` and each other agent of `solution`
  /// (solution[a] is ignored), at most one per other agent: its earliest. Appends to `out`.
  virtual void conflictsWith(const Solution& solution, AgentId a, const Path& path_a,
                             std::vector<Conflict>& out) const = 0;

  /// Whether agents a and b on paths pa and pb collide at any time.
  virtual bool pathsConflict(AgentId a, const Path& pa, AgentId b, const Path& pb) const = 0;

  /// The states of agent `other`'s roadmap (vertices, or points inside edges) that collide with
  /// agent `self` being at state `place`. Appends to `out`.
  virtual void conflictingStates(AgentId self, const Place& place, AgentId other,
                                 std::vector<Place>& out) const = 0;

  /// The motions of agent `other`'s roadmap (waits, or edge sub-steps) that collide with agent
  /// `self` performing motion `motion` over the same unit interval. Appends to `out`.
  virtual void conflictingMotions(AgentId self, const Place& motion, AgentId other,
                                  std::vector<Place>& out) const = 0;

  /// Agents with the same robot type share their roadmap and geometry: every query above
  /// answers the same when one of them replaces another as `self` or as `other`. Solvers use
  /// this to share work between agents. By default every agent is a type of its own.
  virtual std::uint32_t robotType(AgentId a) const { return a; }
};

}  // namespace mrmp
