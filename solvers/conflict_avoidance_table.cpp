#include "solvers/conflict_avoidance_table.hpp"

#include <algorithm>

namespace mrmp {

void ConflictAvoidanceTable::clear() {
  timed_.clear();
  edges_.clear();
  resting_.clear();
  resting_index_.clear();
  last_time_ = -1;
}

void ConflictAvoidanceTable::addPath(const Roadmap& roadmap, const Path& path) {
  if (path.empty()) return;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const PathStep& s = path[i];
    if (auto [c, added] = timed_.insert(vertexKey(s.vertex, s.time), 1); !added) ++*c;
    if (i + 1 < path.size() && path[i + 1].vertex != s.vertex) {
      // Multi-timestep edges are recorded at their start time.
      if (auto [c, added] =
              edges_.insert(edgeKey(roadmap, s.vertex, path[i + 1].vertex, s.time), 1);
          !added) {
        ++*c;
      }
    }
  }
  last_time_ = std::max(last_time_, path.back().time);
  const VertexId goal = path.back().vertex;
  resting_.emplace_back(goal, path.back().time + 1);
  if (auto [c, added] = resting_index_.insert(goal, 1); !added) ++*c;
}

std::uint32_t ConflictAvoidanceTable::atVertex(VertexId v, Timestep t) const noexcept {
  std::uint32_t n = 0;
  if (const auto* c = timed_.find(vertexKey(v, t))) n += *c;
  if (resting_index_.contains(v)) {
    for (const auto& [g, from] : resting_) {
      if (g == v && t >= from) ++n;
    }
  }
  return n;
}

std::uint32_t ConflictAvoidanceTable::onEdge(const Roadmap& roadmap, VertexId u, VertexId v,
                                             Timestep t) const noexcept {
  const auto* c = edges_.find(edgeKey(roadmap, u, v, t));
  return c ? *c : 0;
}

}  // namespace mrmp
