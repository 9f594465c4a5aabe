#pragma once
/// \file
/// Multi-valued decision diagrams: every cost-optimal path of one agent under its constraints.

#include <cstdint>
#include <vector>

#include "mrmp/ids.hpp"
#include "mrmp/path.hpp"
#include "mrmp/roadmap.hpp"
#include "mrmp/solvers/constraint_table.hpp"
#include "mrmp/solvers/distance_table.hpp"

namespace mrmp {

/// The MDD of an agent (Sharon et al., "The increasing cost tree search for optimal multi-agent
/// pathfinding", AIJ 2013; used by ICBS, Boyarski et al., IJCAI 2015): the (vertex, time) states
/// and the moves between them that lie on some path from the start at time 0 to the goal at
/// time `cost()` respecting a ConstraintTable, staying at the goal afterwards. Every path
/// arrives at `cost()` (it does not wait at the goal into it), so length constraints
/// (ConstraintTable::goalFreeFrom() <= cost()) and permanent entries are respected.
///
/// Edges may last several timesteps: an arc of the diagram then spans several time levels, and
/// the agent is inside the edge at the levels in between. A level therefore has places (as in
/// Place) rather than vertices: at integer time t the vertices and edge interiors of the
/// diagram's paths, over [t, t+1] their waits and edge sub-steps. From cost() on, every path is
/// at its goal.
class Mdd {
 public:
  /// A (vertex, time) state; its arcs are arcs()[first_arc .. first_arc + num_arcs).
  struct Node {
    VertexId vertex;
    Timestep time;
    std::uint32_t first_arc;
    std::uint32_t num_arcs;
  };
  /// A move from a node: a wait (edge == kNoEdge, one timestep) or an edge of the roadmap.
  struct Arc {
    std::uint32_t to;  ///< node index
    EdgeId edge;
  };

  /// An empty diagram.
  Mdd() = default;
  /// The diagram of the paths on `roadmap` from `start` to `distances.goal()` that are at the
  /// goal from time `cost` on and respect `table` (reset to that goal). `cost` must be the
  /// optimal cost under `table` (the arrival time of a path the low level found); then every
  /// path of the diagram arrives at `cost`. Empty when no path arrives by `cost`.
  Mdd(const Roadmap& roadmap, VertexId start, const DistanceTable& distances,
      const ConstraintTable& table, Timestep cost);

  /// Whether the diagram has no path.
  bool empty() const noexcept { return nodes_.empty(); }
  /// The paths' arrival time.
  Timestep cost() const noexcept { return cost_; }
  /// The nodes, in increasing time; nodes()[0] is the start, the last one the goal at cost().
  const std::vector<Node>& nodes() const noexcept { return nodes_; }
  /// The arcs, grouped by source node.
  const std::vector<Arc>& arcs() const noexcept { return arcs_; }

  /// Number of distinct places at integer time t over all paths (1 from cost() on; 0 if empty).
  std::uint32_t statesAt(Timestep t) const noexcept;
  /// Number of distinct motions over [t, t+1] over all paths (1 from cost() on; 0 if empty).
  std::uint32_t motionsAt(Timestep t) const noexcept;
  /// Whether every path of the diagram has `place` at time t (`motion`: performs it over
  /// [t, t+1]), so that a constraint removing it raises the agent's cost. False when empty.
  bool onlyPlace(const Place& place, bool motion, Timestep t) const noexcept;
  /// Number of nodes and arcs (a size for caches).
  std::size_t size() const noexcept { return nodes_.size() + arcs_.size(); }

 private:
  Timestep cost_ = 0;
  VertexId goal_ = kNoVertex;
  std::vector<Node> nodes_;
  std::vector<Arc> arcs_;
  std::vector<std::uint32_t> state_count_, motion_count_;  // per time 0..cost_-1
  std::vector<Place> state_first_, motion_first_;          // one place of each level
};

}  // namespace mrmp
