#include "mrmp/path.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace mrmp {

Timestep arrivalTime(const Path& path) noexcept {
  if (path.empty()) return 0;
  std::size_t i = path.size() - 1;
  while (i > 0 && path[i - 1].vertex == path.back().vertex) --i;
  return path[i].time;
}

void trimTrailingWaits(Path& path) {
  while (path.size() >= 2 && path[path.size() - 2].vertex == path.back().vertex) path.pop_back();
}

long long sumOfCosts(const Solution& solution) noexcept {
  long long soc = 0;
  for (const auto& p : solution) soc += arrivalTime(p);
  return soc;
}

Timestep makespan(const Solution& solution) noexcept {
  Timestep m = 0;
  for (const auto& p : solution) m = std::max(m, arrivalTime(p));
  return m;
}

void expandPath(const Roadmap& roadmap, const Path& path, Timestep horizon,
                std::vector<Place>& states, std::vector<Place>& motions) {
  if (path.empty()) throw std::invalid_argument("expandPath: empty path");
  if (path.front().time != 0) throw std::invalid_argument("expandPath: path does not start at 0");
  states.assign(horizon + 1, Place{});
  motions.assign(horizon + 1, Place{});
  Timestep t = 0;
  for (std::size_t i = 0; i + 1 < path.size() && t <= horizon; ++i) {
    const VertexId u = path[i].vertex;
    const VertexId v = path[i + 1].vertex;
    const Timestep dt = path[i + 1].time - path[i].time;
    if (u == v) {
      if (dt != 1) {
        throw std::invalid_argument("expandPath: wait of " + std::to_string(dt) +
                                    " timesteps at step " + std::to_string(i));
      }
      states[t] = vertexPlace(u);
      motions[t] = vertexPlace(u);
      ++t;
      continue;
    }
    const EdgeId e = roadmap.findEdge(u, v);
    if (e == kNoEdge) {
      throw std::invalid_argument("expandPath: no edge " + std::to_string(u) + "->" +
                                  std::to_string(v) + " at step " + std::to_string(i));
    }
    if (roadmap.duration(e) != dt) {
      throw std::invalid_argument(
          "expandPath: edge " + std::to_string(u) + "->" + std::to_string(v) + " takes " +
          std::to_string(roadmap.duration(e)) + " timesteps, not " + std::to_string(dt));
    }
    for (Timestep k = 0; k < dt && t <= horizon; ++k, ++t) {
      states[t] = k == 0 ? vertexPlace(u) : Place{u, e, k};
      motions[t] = Place{u, e, k};
    }
  }
  const VertexId last = path.back().vertex;
  for (; t <= horizon; ++t) {
    states[t] = vertexPlace(last);
    motions[t] = vertexPlace(last);
  }
}

void PathCursor::advance(Timestep t) noexcept {
  const Path& p = *path_;
  while (i_ + 1 < p.size() && p[i_ + 1].time <= t) ++i_;
}

Place PathCursor::stateAt(Timestep t) noexcept {
  advance(t);
  const Path& p = *path_;
  if (i_ + 1 >= p.size() || p[i_].time == t) return vertexPlace(p[i_].vertex);
  const VertexId u = p[i_].vertex;
  const VertexId v = p[i_ + 1].vertex;
  if (u == v) return vertexPlace(u);
  return Place{u, roadmap_->findEdge(u, v), t - p[i_].time};
}

Place PathCursor::motionAt(Timestep t) noexcept {
  advance(t);
  const Path& p = *path_;
  if (i_ + 1 >= p.size()) return vertexPlace(p[i_].vertex);
  const VertexId u = p[i_].vertex;
  const VertexId v = p[i_ + 1].vertex;
  if (u == v) return vertexPlace(u);
  return Place{u, roadmap_->findEdge(u, v), t - p[i_].time};
}

}  // namespace mrmp
