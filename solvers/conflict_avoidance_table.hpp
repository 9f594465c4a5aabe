#pragma once
/// \file
/// Soft information for the low-level search's tie-breaking: where the other agents are.

#include <cstdint>

#include "mrmp/path.hpp"
#include "mrmp/roadmap.hpp"
#include "solvers/detail/flat_hash.hpp"

namespace mrmp {

/// Conflict avoidance table (Standley 2010; used for tie-breaking in CBS by Sharon et al. 2015):
/// for each (vertex, time) and (undirected edge, time), how many other agents occupy it, with
/// agents resting at their goals counted from their arrival on.
///
/// It counts exact occupancy of the same roadmap elements only. Under the study's conflict model
/// at resolution 1 that is exactly the set of conflicts; at higher resolutions it is a cheap
/// proxy (agents on the same vertex or edge always conflict, neighbours may too). It only
/// breaks ties between equally short paths, so it never changes a solver's costs.
class ConflictAvoidanceTable {
 public:
  /// Empties the table.
  void clear();
  /// Adds the occupancy of `path` on `roadmap` (an agent other than the one searching).
  void addPath(const Roadmap& roadmap, const Path& path);
  /// Number of entries at vertex v at time t.
  std::uint32_t atVertex(VertexId v, Timestep t) const noexcept;
  /// Number of entries on the undirected edge {u, v} of `roadmap` (u != v) started at time t.
  std::uint32_t onEdge(const Roadmap& roadmap, VertexId u, VertexId v, Timestep t) const noexcept;
  /// Latest time with a time-specific entry (-1 when empty).
  Timestep lastTime() const noexcept { return last_time_; }
  /// Whether the table is empty.
  bool empty() const noexcept { return timed_.empty() && resting_.empty(); }

 private:
  static std::uint64_t vertexKey(VertexId v, Timestep t) noexcept {
    return (std::uint64_t(v) << 32) | std::uint32_t(t);
  }
  static std::uint64_t edgeKey(const Roadmap& roadmap, VertexId u, VertexId v,
                               Timestep t) noexcept {
    // The undirected edge is named by its direction from the smaller vertex.
    const EdgeId e = u < v ? roadmap.findEdge(u, v) : roadmap.findEdge(v, u);
    return (std::uint64_t(e) << 32) | std::uint32_t(t);
  }

  detail::FlatMap64 timed_;
  detail::FlatMap64 edges_;
  std::vector<std::pair<VertexId, Timestep>> resting_;  // (goal, from) of agents at rest
  detail::FlatMap64 resting_index_;                     // vertex -> count of resting entries
  Timestep last_time_ = -1;
};

}  // namespace mrmp
