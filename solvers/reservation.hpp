#pragma once
/// \file
/// Turning other agents' paths into low-level restrictions, through the conflict model.

#include <vector>

#include "mrmp/conflict_checker.hpp"
#include "mrmp/path.hpp"
#include "mrmp/solvers/constraint_table.hpp"

namespace mrmp {

/// One restriction derived from another agent's path: being at a vertex, starting an edge or
/// waiting at a vertex at time t, or from time t on (permanent).
struct Reservation {
  enum class Kind : std::uint8_t { Vertex, Edge, Wait };
  Kind kind;
  bool permanent;
  std::uint32_t id;  ///< vertex or edge of the restricted agent's roadmap
  Timestep t;
};

/// Everything agent `self` must avoid so as not to collide with agent `other` following `path`
/// on `other_roadmap`: for every time, the states and motions of self's roadmap that conflict
/// with other's state and motion (ConflictChecker::conflictingStates / conflictingMotions);
/// after other's path ends, permanently, those conflicting with it resting at its last vertex.
/// Appends to `out`.
void reservationsFor(const ConflictChecker& conflicts, AgentId self, AgentId other,
                     const Roadmap& other_roadmap, const Path& path, std::vector<Reservation>& out);

/// Everything agent `self` must avoid at every time >= `from` so as not to collide with agent
/// `other` resting at vertex `at` of its roadmap: permanent reservations of the states and
/// motions of self's roadmap that conflict with it (what reservationsFor adds after a path's
/// end). Appends to `out`.
void restingReservations(const ConflictChecker& conflicts, AgentId self, AgentId other, VertexId at,
                         Timestep from, std::vector<Reservation>& out);

/// What agent `self` must avoid at time t so as not to collide with agent `other` at state
/// `state` then, and, when `motion` is not null, over [t, t+1] with other performing `*motion`
/// (timed reservations). Appends to `out`.
void momentReservations(const ConflictChecker& conflicts, AgentId self, AgentId other,
                        const Place& state, Timestep t, const Place* motion,
                        std::vector<Reservation>& out);

/// Adds reservations to a constraint table, each `shift` timesteps later.
void addReservations(const std::vector<Reservation>& reservations, ConstraintTable& table,
                     Timestep shift = 0);

}  // namespace mrmp
