#pragma once
/// \file
/// Rectangle symmetry reasoning for CBS on 4-connected unit lattices (Li, Harabor, Stuckey, Ma,
/// Koenig, "Symmetry-Breaking Constraints for Grid-Based Multi-Agent Path Finding", AAAI 2019),
/// under our conflict model at any lattice resolution.
///
/// It applies to two agents on one lattice roadmap (Roadmap::lattice()) whose edges all join
/// lattice neighbours (4-connected) and take one timestep, where the conflict model makes the
/// two agents' robot types collide whenever they are at one vertex at one time. On such a
/// roadmap no path reaches a vertex earlier than its lattice (Manhattan) distance from the
/// start, and a path that arrives exactly then is monotone: it never moves back along either
/// axis, and it is at every vertex on the way at that vertex's distance from the start.
///
/// The rectangle. Flip the axes so that both agents' current paths move towards non-negative
/// x and y over their first steps (each path's "Manhattan prefix": the steps at which it is
/// still at its distance from its start S). Let the starts have equal coordinate sums,
/// S_v.x > S_h.x and S_h.y > S_v.y (agent v lies below and to the right of agent h), and
/// take R_s = (S_v.x, S_h.y) and a corner R_g >= R_s (the smaller coordinates of two points
/// on the prefixes). Then a vertex c in the rectangle [R_s, R_g] is at one distance from both
/// starts. The barriers:
/// - B_v: agent v is not at (x, R_g.y) at time |(x, R_g.y) - S_v| for any x in [R_s.x, R_g.x]
///   (the rectangle's far row, each point at the earliest time v can be there);
/// - B_h: agent h is not at (R_g.x, y) at time |(R_g.x, y) - S_h| for y in [R_s.y, R_g.y].
///
/// Every pair of paths that breaks both barriers collides, so every solution keeps one of
/// them, and the two barriers are the branches of a rectangle conflict. Proof: a path of v at a
/// point of its barrier at that time is monotone up to there, so it enters the rectangle through
/// its near row (S_v lies straight below R_s) and crosses it to the far row; h's path likewise
/// crosses it from its near column to its far column. A 4-connected path from the bottom row
/// of a rectangle of lattice points to its top row and one from its left column to its right
/// column share a point c; both agents are at c at their distance to it, which is the same
/// time, and there they collide.
///
/// A rectangle is proposed only when both current paths break their barrier (so both children
/// differ from the node). Candidate corners come from the points of the two Manhattan prefixes
/// at the conflict's time and at the prefixes' ends, and, given the agents' MDDs, at every time
/// in between where the MDD has one vertex. With MDDs, a barrier that every path of its agent's
/// MDD breaks raises that agent's cost (its prefix point is in every MDD path, and the barrier
/// spans the whole width that path can cross the far row in); the reasoner prefers rectangles
/// where both do (cardinal), then one, then the largest area.
///
/// Unlike the published version, the rectangle always starts at the agents' start vertices at
/// time 0 (where "no earlier than the distance" holds for every path below the node, not only
/// for the MDD's), and the barriers are whole (not cut to the MDD's vertices).

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

#include "mrmp/conflict.hpp"
#include "mrmp/conflict_checker.hpp"
#include "mrmp/constraint.hpp"
#include "mrmp/instance.hpp"
#include "mrmp/path.hpp"
#include "mrmp/solvers/mdd.hpp"

namespace mrmp::detail {

/// Rectangle reasoning within one CBS search (not thread-safe; one per solve).
class RectangleReasoner {
 public:
  RectangleReasoner(const Instance& instance, const ConflictChecker& conflicts);

  /// A rectangle conflict's branches and how good they are.
  struct Rectangle {
    std::array<Constraint, 2> branches;  ///< barriers (ConstraintKind::Barrier) of c.a and c.b
    int cardinal = 0;                    ///< branches that raise their agent's cost (0..2)
    long long area = 0;                  ///< lattice points in the rectangle
  };

  /// The best rectangle for the two agents of `conflict` in `solution`, or nothing when the
  /// roadmap, the conflict model or the paths do not allow one. `mdd_a`, `mdd_b` (may be null)
  /// are the agents' MDDs at their current costs.
  std::optional<Rectangle> find(const Conflict& conflict, const Solution& solution,
                                const Mdd* mdd_a, const Mdd* mdd_b);

 private:
  // Whether every edge of `roadmap` joins lattice neighbours and takes one timestep (cached).
  bool unitLattice(const Roadmap& roadmap);
  // Whether agents a and b collide at vertex v at one time (cached per pair of robot types).
  bool collideAt(AgentId a, AgentId b, VertexId v);

  const Instance& instance_;
  const ConflictChecker& conflicts_;
  std::unordered_map<const Roadmap*, bool> unit_lattice_;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::int8_t>> collide_;
  std::vector<Place> scratch_;
};

}  // namespace mrmp::detail
