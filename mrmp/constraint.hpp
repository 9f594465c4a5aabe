#pragma once
/// \file
/// CBS motion constraints.

#include <cstdint>

#include "mrmp/ids.hpp"
#include "mrmp/path.hpp"

namespace mrmp {

/// The kind of a motion constraint.
enum class ConstraintKind : std::uint8_t {
  Vertex,  ///< the agent may not be at vertex `from` at time t
  Edge,    ///< the agent may not start traversing from->to at time t (from == to: wait [t, t+1])
  /// The agent's arrival at its goal (the start of its final stay) must be later than t: it may
  /// be at its goal at t, but not have finished by then (target reasoning's length constraint).
  Length,
  /// At no time >= t may the agent be at a place (state, wait or edge sub-step) that conflicts
  /// with agent `other` resting at vertex `from` (target reasoning: `other` at its goal).
  AvoidResting,
  /// The agent may not be at vertex `from` at any time in [0, t] (corridor reasoning).
  Range,
  /// The agent must be at vertex `from` at time t and, unless `to` is kNoVertex, at `to` at
  /// t + 1 (waiting when to == from, else traversing that edge of one timestep); every other
  /// agent must keep off the places and motions that conflict with it then (disjoint splitting).
  Positive,
  /// The agent may not be at any lattice point of the straight lattice segment from vertex
  /// `from` to vertex `to` (one lattice row or column; lattice roadmaps only) at time t minus
  /// the point's lattice distance to `to`: `to` at t, its neighbour towards `from` at t - 1, and
  /// so on (rectangle reasoning's barrier). Points without a vertex are skipped.
  Barrier,
};

/// Forbids one agent one vertex at one time, or one edge (or wait) started at one time; or, for
/// target reasoning, bounds its arrival time from below (Length), or keeps it away from another
/// agent resting at its goal from t on (AvoidResting); or forbids it one vertex at every time up
/// to t (Range); or requires it at one place at one time (Positive); or forbids it a lattice
/// segment at times that rise along it (Barrier).
struct Constraint {
  AgentId agent = 0;
  ConstraintKind kind = ConstraintKind::Vertex;
  VertexId from = kNoVertex;
  VertexId to = kNoVertex;
  Timestep t = 0;
  AgentId other = 0;  ///< AvoidResting: the resting agent
};

/// The constraint that removes `place` (a state at integer time t, or a motion over [t, t+1]) from
/// `agent`'s options: its vertex at t, or the edge (or wait) it is on, at the time it entered it.
inline Constraint constraintFor(AgentId agent, const Place& place, bool is_motion, Timestep t,
                                const Roadmap& roadmap) noexcept {
  if (place.atVertex()) {
    if (is_motion) return Constraint{agent, ConstraintKind::Edge, place.vertex, place.vertex, t};
    return Constraint{agent, ConstraintKind::Vertex, place.vertex, place.vertex, t};
  }
  return Constraint{agent, ConstraintKind::Edge, roadmap.source(place.edge),
                    roadmap.target(place.edge), t - place.step};
}

}  // namespace mrmp
