#pragma once
// An independent optimal solver for tiny instances, for testing: Dijkstra over joint states
// (every agent's vertex plus which agents have finished for good), with collisions decided from
// the robots' geometry (FCL) at the vertices and at the motions' midpoints. Nothing here uses a
// solver's tables or the conflict checker's stencils.

#include <cstdint>
#include <map>
#include <optional>
#include <queue>
#include <vector>

#include "mrmp/geometric_model.hpp"
#include "mrmp/instance.hpp"

namespace mrmp::testing {

/// Optimal sum of costs (timesteps) of `instance` under the midpoint conflict model of
/// `geometry`, or nullopt when no solution exists. All agents must share one unit-duration
/// roadmap; the joint state space must be small.
inline std::optional<long long> bruteForceOptimum(const Instance& instance,
                                                  const GeometricModel& geometry) {
  const Roadmap& r = instance.roadmap(0);
  const std::size_t n = instance.size();
  const std::size_t nv = r.numVertices();
  // Per vertex: the moves (targets), the wait first.
  std::vector<std::vector<VertexId>> moves(nv);
  for (VertexId v = 0; v < nv; ++v) {
    moves[v].push_back(v);
    for (EdgeId e = r.edgesBegin(v); e < r.edgesEnd(v); ++e) moves[v].push_back(r.target(e));
  }
  // Pairwise collision of states and of motions, from the geometry (agents 0 and 1 share a body).
  std::vector<char> state_hit(nv * nv);
  for (VertexId u = 0; u < nv; ++u) {
    for (VertexId v = 0; v < nv; ++v)
      state_hit[u * nv + v] = geometry.overlap(0, r.config(u), 1, r.config(v));
  }
  std::map<std::pair<std::pair<VertexId, VertexId>, std::pair<VertexId, VertexId>>, bool>
      motion_hit;
  auto motions_collide = [&](VertexId a0, VertexId a1, VertexId b0, VertexId b1) {
    const auto key = std::make_pair(std::make_pair(a0, a1), std::make_pair(b0, b1));
    auto it = motion_hit.find(key);
    if (it != motion_hit.end()) return it->second;
    const double ma[2] = {(r.config(a0)[0] + r.config(a1)[0]) / 2,
                          (r.config(a0)[1] + r.config(a1)[1]) / 2};
    const double mb[2] = {(r.config(b0)[0] + r.config(b1)[0]) / 2,
                          (r.config(b0)[1] + r.config(b1)[1]) / 2};
    const bool hit = geometry.overlap(0, ma, 1, mb);
    motion_hit.emplace(key, hit);
    return hit;
  };

  // Joint state: vertices and a finished mask, packed.
  using State = std::pair<std::vector<VertexId>, std::uint32_t>;
  std::map<State, long long> dist;
  using Item = std::pair<long long, State>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  State start;
  for (const Agent& a : instance.agents) start.first.push_back(a.start);
  start.second = 0;
  dist[start] = 0;
  open.push({0, start});
  const std::uint32_t all = (1u << n) - 1;
  while (!open.empty()) {
    auto [d, s] = open.top();
    open.pop();
    if (dist[s] != d) continue;
    if (s.second == all) return d;
    // Finishing is free for an agent at its goal.
    for (std::size_t a = 0; a < n; ++a) {
      if (!(s.second >> a & 1) && s.first[a] == instance.agents[a].goal) {
        State f = s;
        f.second |= 1u << a;
        auto [it, added] = dist.emplace(f, d);
        if (added || d < it->second) {
          it->second = d;
          open.push({d, f});
        }
      }
    }
    // Every joint move of the unfinished agents; each pays one timestep.
    std::vector<std::size_t> choice(n, 0);
    const long long step_cost = n - __builtin_popcount(s.second);
    while (true) {
      std::vector<VertexId> next(n);
      for (std::size_t a = 0; a < n; ++a) {
        next[a] = (s.second >> a & 1) ? s.first[a] : moves[s.first[a]][choice[a]];
      }
      bool ok = true;
      for (std::size_t a = 0; a < n && ok; ++a) {
        for (std::size_t b = a + 1; b < n && ok; ++b) {
          ok = !state_hit[next[a] * nv + next[b]] &&
               !motions_collide(s.first[a], next[a], s.first[b], next[b]);
        }
      }
      if (ok) {
        State t{next, s.second};
        auto [it, added] = dist.emplace(t, d + step_cost);
        if (added || d + step_cost < it->second) {
          it->second = d + step_cost;
          open.push({d + step_cost, t});
        }
      }
      std::size_t a = 0;
      for (; a < n; ++a) {
        if (s.second >> a & 1) continue;
        if (++choice[a] < moves[s.first[a]].size()) break;
        choice[a] = 0;
      }
      if (a == n) break;
    }
  }
  return std::nullopt;
}

}  // namespace mrmp::testing
