#pragma once
/// \file
/// Exact distances to a goal: the low-level search's heuristic.

#include <map>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

#include "mrmp/ids.hpp"
#include "mrmp/roadmap.hpp"
#include "mrmp/termination.hpp"

namespace mrmp {

/// Shortest travel time (timesteps) from every vertex to one goal, ignoring other agents.
/// Computed by a reverse Dijkstra (a BFS on unit-duration roadmaps); roadmaps are symmetric.
class DistanceTable {
 public:
  /// Unreachable vertices have this distance.
  static constexpr Timestep kUnreachable = kNever;

  /// Computes distances to `goal` on `roadmap`. Checks `termination` (may be null) before the
  /// first vertex and every 65536 vertices, and throws Interrupted when it says stop (a long
  /// build on a large roadmap must not outlast the solve's deadline).
  DistanceTable(const Roadmap& roadmap, VertexId goal, const Termination* termination = nullptr);

  /// The goal.
  VertexId goal() const noexcept { return goal_; }
  /// Travel time from v to the goal, or kUnreachable.
  Timestep operator[](VertexId v) const noexcept { return dist_[v]; }
  /// Whether v can reach the goal.
  bool reachable(VertexId v) const noexcept { return dist_[v] != kUnreachable; }

 private:
  VertexId goal_;
  std::vector<Timestep> dist_;
};

/// Distance tables shared between the agents of an instance, and between instances on the same
/// roadmaps (a sweep reuses one cache per roadmap). Thread-safe.
class DistanceCache {
 public:
  /// The table of (roadmap, goal), computed on first use. A table being computed checks
  /// `termination` (may be null) as DistanceTable does and, when stopped, is not kept: get()
  /// throws Interrupted.
  std::shared_ptr<const DistanceTable> get(const Roadmap& roadmap, VertexId goal,
                                           const Termination* termination = nullptr);
  /// Number of tables held.
  std::size_t size() const;
  /// Drops every table.
  void clear();

 private:
  mutable std::mutex mutex_;
  std::map<std::pair<const Roadmap*, VertexId>, std::shared_ptr<const DistanceTable>> tables_;
};

}  // namespace mrmp
