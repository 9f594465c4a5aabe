#pragma once
/// \file
/// A conflict between two agents of a solution.

#include <cstdint>

#include "mrmp/ids.hpp"
#include "mrmp/path.hpp"

namespace mrmp {

/// What kind of occupancy collides.
enum class ConflictKind : std::uint8_t {
  Vertex,  ///< both agents' places at integer time t collide
  Motion,  ///< both agents' motions over [t, t+1] collide (edge midpoints or swept volumes)
};

/// Agents a < b collide at time t: at their states `place_a` / `place_b` (Vertex), or during their
/// motions over [t, t+1] (Motion).
struct Conflict {
  ConflictKind kind = ConflictKind::Vertex;
  Timestep t = 0;
  AgentId a = 0;
  AgentId b = 0;
  Place place_a;
  Place place_b;
};

/// Total order of conflicts used to pick "the first": by time, vertex conflicts at t before motion
/// conflicts over [t, t+1], then by agent ids.
inline bool earlier(const Conflict& x, const Conflict& y) noexcept {
  if (x.t != y.t) return x.t < y.t;
  if (x.kind != y.kind) return x.kind == ConflictKind::Vertex;
  if (x.a != y.a) return x.a < y.a;
  return x.b < y.b;
}

}  // namespace mrmp
