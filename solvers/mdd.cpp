#include "mrmp/solvers/mdd.hpp"

#include "mrmp/solvers/detail/flat_hash.hpp"

namespace mrmp {
namespace {

bool samePlace(const Place& a, const Place& b) noexcept {
  if (a.atVertex() || b.atVertex()) return a.atVertex() && b.atVertex() && a.vertex == b.vertex;
  return a.edge == b.edge && a.step == b.step;
}

}  // namespace

Mdd::Mdd(const Roadmap& roadmap, VertexId start, const DistanceTable& distances,
         const ConstraintTable& table, Timestep cost)
    : cost_(cost), goal_(distances.goal()) {
  if (cost < 0 || !distances.reachable(start) || distances[start] > cost ||
      table.goalFreeFrom() > cost || table.vertexForbidden(start, 0)) {
    return;
  }
  // Forward: every state reachable from the start that can still reach the goal by `cost`.
  struct State {
    VertexId vertex;
    Timestep time;
    std::uint32_t first_arc = 0, num_arcs = 0;
  };
  std::vector<State> states;
  std::vector<Arc> arcs;  // `to` indexes `states`
  std::vector<std::vector<std::uint32_t>> layer(std::size_t(cost) + 1);
  detail::FlatMap64 index;
  auto get = [&](VertexId v, Timestep t) {
    auto [slot, added] =
        index.insert((std::uint64_t(v) << 32) | std::uint32_t(t), std::uint32_t(states.size()));
    if (added) {
      states.push_back(State{v, t});
      layer[t].push_back(*slot);
    }
    return *slot;
  };
  get(start, 0);
  for (Timestep t = 0; t < cost; ++t) {
    for (std::size_t k = 0; k < layer[t].size(); ++k) {
      const std::uint32_t i = layer[t][k];
      const VertexId v = states[i].vertex;
      const auto first = std::uint32_t(arcs.size());
      // No wait into the goal at `cost`: such a path would arrive earlier (which only a length
      // constraint, ConstraintTable::requireArrivalAfter, can forbid).
      if (t + 1 + distances[v] <= cost && !(v == goal_ && t + 1 == cost) &&
          !table.waitForbidden(v, t) && !table.vertexForbidden(v, t + 1)) {
        const std::uint32_t to = get(v, t + 1);
        arcs.push_back(Arc{to, kNoEdge});
      }
      for (EdgeId e = roadmap.edgesBegin(v); e < roadmap.edgesEnd(v); ++e) {
        const VertexId u = roadmap.target(e);
        const Timestep arrive = t + roadmap.duration(e);
        if (arrive > cost || !distances.reachable(u) || arrive + distances[u] > cost ||
            table.edgeForbidden(e, t) || table.vertexForbidden(u, arrive)) {
          continue;
        }
        const std::uint32_t to = get(u, arrive);
        arcs.push_back(Arc{to, e});
      }
      states[i].first_arc = first;
      states[i].num_arcs = std::uint32_t(arcs.size()) - first;
    }
  }
  const std::uint32_t* goal = index.find((std::uint64_t(goal_) << 32) | std::uint32_t(cost));
  if (!goal) return;

  // Backward: keep the states from which the goal at `cost` is reached.
  std::vector<char> alive(states.size(), 0);
  alive[*goal] = 1;
  for (Timestep t = cost - 1; t >= 0; --t) {
    for (const std::uint32_t i : layer[t]) {
      for (std::uint32_t k = 0; k < states[i].num_arcs && !alive[i]; ++k) {
        alive[i] = alive[arcs[states[i].first_arc + k].to];
      }
    }
  }
  // Renumber in time order and keep the arcs between kept states.
  std::vector<std::uint32_t> renumber(states.size(), std::uint32_t(-1));
  for (Timestep t = 0; t <= cost; ++t) {
    for (const std::uint32_t i : layer[t]) {
      if (alive[i]) {
        renumber[i] = std::uint32_t(nodes_.size());
        nodes_.push_back(Node{states[i].vertex, t, 0, 0});
      }
    }
  }
  state_count_.assign(std::size_t(cost), 0);
  motion_count_.assign(std::size_t(cost), 0);
  state_first_.assign(std::size_t(cost), Place{});
  motion_first_.assign(std::size_t(cost), Place{});
  auto count = [](std::vector<std::uint32_t>& n, std::vector<Place>& first, Timestep t,
                  const Place& p) {
    if (n[t]++ == 0) first[t] = p;
  };
  for (Node& node : nodes_) {
    if (node.time < cost) count(state_count_, state_first_, node.time, vertexPlace(node.vertex));
  }
  for (std::uint32_t i = 0; i < states.size(); ++i) {
    if (!alive[i]) continue;
    Node& node = nodes_[renumber[i]];
    node.first_arc = std::uint32_t(arcs_.size());
    for (std::uint32_t k = 0; k < states[i].num_arcs; ++k) {
      const Arc& a = arcs[states[i].first_arc + k];
      if (!alive[a.to]) continue;
      arcs_.push_back(Arc{renumber[a.to], a.edge});
      const Timestep t0 = node.time;
      if (a.edge == kNoEdge) {
        count(motion_count_, motion_first_, t0, vertexPlace(node.vertex));
        continue;
      }
      const Timestep d = roadmap.duration(a.edge);
      for (Timestep s = 0; s < d; ++s) {
        const Place inside{node.vertex, a.edge, s};
        count(motion_count_, motion_first_, t0 + s, inside);
        if (s > 0) count(state_count_, state_first_, t0 + s, inside);
      }
    }
    node.num_arcs = std::uint32_t(arcs_.size()) - node.first_arc;
  }
}

std::uint32_t Mdd::statesAt(Timestep t) const noexcept {
  if (empty() || t < 0) return 0;
  return t >= cost_ ? 1 : state_count_[t];
}

std::uint32_t Mdd::motionsAt(Timestep t) const noexcept {
  if (empty() || t < 0) return 0;
  return t >= cost_ ? 1 : motion_count_[t];
}

bool Mdd::onlyPlace(const Place& place, bool motion, Timestep t) const noexcept {
  if (empty() || t < 0) return false;
  if (t >= cost_) return samePlace(place, vertexPlace(goal_));
  if (motion) return motion_count_[t] == 1 && samePlace(place, motion_first_[t]);
  return state_count_[t] == 1 && samePlace(place, state_first_[t]);
}

}  // namespace mrmp
