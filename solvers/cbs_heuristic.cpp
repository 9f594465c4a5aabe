#include "mrmp/solvers/cbs_heuristic.hpp"

#include <algorithm>

#include "mrmp/error.hpp"
#include "mrmp/solvers/detail/flat_hash.hpp"

namespace mrmp {

const char* toString(CbsHeuristic h) noexcept {
  switch (h) {
    case CbsHeuristic::None:
      return "none";
    case CbsHeuristic::Cg:
      return "cg";
    case CbsHeuristic::Dg:
      return "dg";
  }
  return "none";
}

CbsHeuristic parseCbsHeuristic(const std::string& key, const std::string& value) {
  for (const CbsHeuristic h : {CbsHeuristic::None, CbsHeuristic::Cg, CbsHeuristic::Dg}) {
    if (value == toString(h)) return h;
  }
  throw InputError("parameter '" + key + "': expected none, cg or dg, got '" + value + "'");
}

namespace detail {
namespace {

// Whether `edges` has a vertex cover of at most k vertices besides those marked in `in`.
// Decrements `budget` per step; returns false with budget 0 when it runs out.
bool coverable(const std::vector<std::pair<AgentId, AgentId>>& edges, std::vector<char>& in,
               long long k, std::uint64_t& budget) {
  if (budget == 0) return false;
  --budget;
  for (const auto& [u, v] : edges) {
    if (in[u] || in[v]) continue;
    if (k == 0) return false;
    for (const AgentId w : {u, v}) {
      in[w] = 1;
      const bool ok = coverable(edges, in, k - 1, budget);
      in[w] = 0;
      if (ok) return true;
      if (budget == 0) return false;
    }
    return false;
  }
  return true;
}

std::uint64_t placeKey(const Place& p) noexcept {
  if (p.atVertex()) return p.vertex;
  return (std::uint64_t(1) << 63) | (std::uint64_t(p.edge) << 20) | std::uint64_t(p.step);
}

// An MDD unrolled into unit timesteps: positions are its nodes and the interior points of its
// multi-timestep arcs; each position has its place and its moves (next position, motion).
struct UnitSteps {
  struct Move {
    std::uint32_t next;
    Place motion;
  };
  std::vector<Place> place;
  std::vector<std::vector<Move>> moves;
  std::uint32_t goal = 0;

  UnitSteps(const Roadmap& roadmap, const Mdd& mdd) {
    const auto& nodes = mdd.nodes();
    const auto& arcs = mdd.arcs();
    place.reserve(nodes.size());
    for (const Mdd::Node& n : nodes) place.push_back(vertexPlace(n.vertex));
    moves.resize(nodes.size());
    for (std::uint32_t i = 0; i < nodes.size(); ++i) {
      const Mdd::Node& n = nodes[i];
      for (std::uint32_t k = n.first_arc; k < n.first_arc + n.num_arcs; ++k) {
        const Mdd::Arc& a = arcs[k];
        if (a.edge == kNoEdge) {
          moves[i].push_back({a.to, vertexPlace(n.vertex)});
          continue;
        }
        std::uint32_t from = i;
        const Timestep d = roadmap.duration(a.edge);
        for (Timestep s = 0; s < d; ++s) {
          std::uint32_t next = a.to;
          if (s + 1 < d) {
            next = std::uint32_t(place.size());
            place.push_back(Place{n.vertex, a.edge, s + 1});
            moves.emplace_back();
          }
          moves[from].push_back({next, Place{n.vertex, a.edge, s}});
          from = next;
        }
      }
    }
    goal = std::uint32_t(nodes.size() - 1);
    moves[goal].push_back({goal, place[goal]});  // from cost() on, the agent waits at its goal
  }
};

}  // namespace

long long minimumVertexCover(const std::vector<std::pair<AgentId, AgentId>>& edges,
                             std::uint64_t budget) {
  if (edges.empty()) return 0;
  AgentId top = 0;
  for (const auto& [u, v] : edges) top = std::max({top, u, v});
  std::vector<char> in(std::size_t(top) + 1, 0);
  // A maximal matching's size is a lower bound to start from.
  long long k = 0;
  for (const auto& [u, v] : edges) {
    if (!in[u] && !in[v]) {
      in[u] = in[v] = 1;
      ++k;
    }
  }
  std::fill(in.begin(), in.end(), 0);
  for (;; ++k) {
    if (coverable(edges, in, k, budget)) return k;
    if (budget == 0) return k;  // no cover of k - 1 or fewer exists
  }
}

bool PlaceCollisions::collide(AgentId a, const Place& pa, AgentId b, const Place& pb, bool motion) {
  auto& index = index_[{checker_.robotType(a), checker_.robotType(b), motion}];
  if (!index) index = std::make_unique<FlatMap64>();
  auto [slot, added] = index->insert(placeKey(pa), std::uint32_t(ranges_.size()));
  if (added) {
    out_.clear();
    if (motion) {
      checker_.conflictingMotions(a, pa, b, out_);
    } else {
      checker_.conflictingStates(a, pa, b, out_);
    }
    const auto begin = std::uint32_t(keys_.size());
    for (const Place& p : out_) keys_.push_back(placeKey(p));
    std::sort(keys_.begin() + begin, keys_.end());
    ranges_.push_back({begin, std::uint32_t(keys_.size())});
  }
  const auto [begin, end] = ranges_[*slot];
  return std::binary_search(keys_.begin() + begin, keys_.begin() + end, placeKey(pb));
}

void PlaceCollisions::clear() {
  index_.clear();
  ranges_.clear();
  keys_.clear();
}

bool mddsAlwaysConflict(PlaceCollisions& collisions, const Roadmap& roadmap_a, AgentId a,
                        const Mdd& ma, const Roadmap& roadmap_b, AgentId b, const Mdd& mb,
                        std::uint64_t budget) {
  if (ma.empty() || mb.empty()) return false;
  const UnitSteps ua(roadmap_a, ma), ub(roadmap_b, mb);
  auto states = [&](const Place& pa, const Place& pb) {
    return collisions.collide(a, pa, b, pb, false);
  };
  auto motions = [&](const Place& pa, const Place& pb) {
    return collisions.collide(a, pa, b, pb, true);
  };
  // Depth first: when the agents are independent (the common case) a conflict-free pair of
  // paths turns up after a few steps. A pair of positions fixes the time (but for both goals,
  // the end), so each is explored once.
  if (states(ua.place[0], ub.place[0])) return true;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> stack{{0, 0}};
  FlatMap64 seen;
  seen.insert(0, 0);
  while (!stack.empty()) {
    const auto [pa, pb] = stack.back();
    stack.pop_back();
    if (pa == ua.goal && pb == ub.goal) return false;
    for (const UnitSteps::Move& x : ua.moves[pa]) {
      for (const UnitSteps::Move& y : ub.moves[pb]) {
        if (budget == 0) return false;
        --budget;
        if (motions(x.motion, y.motion)) continue;
        if (states(ua.place[x.next], ub.place[y.next])) continue;
        if (!seen.insert((std::uint64_t(x.next) << 32) | y.next, 0).second) continue;
        stack.push_back({x.next, y.next});
      }
    }
  }
  return true;
}

CbsReasoner::CbsReasoner(const Instance& instance, const ConflictChecker& checker,
                         std::function<const DistanceTable&(AgentId)> distances, TableFiller fill)
    : instance_(instance),
      checker_(checker),
      distances_(std::move(distances)),
      fill_(std::move(fill)),
      collisions_(checker) {}

const Mdd& CbsReasoner::mdd(AgentId a, std::uint32_t cnode, Timestep cost) {
  auto& slot = mdds_[(std::uint64_t(a) << 32) | cnode];
  if (!slot) {
    const DistanceTable& d = distances_(a);
    table_.reset(d.goal());
    fill_(a, cnode, table_);
    slot = std::make_unique<Mdd>(instance_.roadmap(a), instance_.agents[a].start, d, table_, cost);
    mdd_size_ += slot->size();
  }
  return *slot;
}

void CbsReasoner::startNode() {
  // About 16 bytes per node and arc: 64 MiB of diagrams at most.
  if (mdd_size_ > (std::size_t(1) << 22)) {
    mdds_.clear();
    mdd_size_ = 0;
  }
  if (dependent_.size() > (std::size_t(1) << 20)) dependent_.clear();
  if (collisions_.size() > (std::size_t(1) << 24)) collisions_.clear();
}

Cardinality CbsReasoner::classify(const Conflict& c, const Mdd& ma, const Mdd& mb) noexcept {
  const bool motion = c.kind == ConflictKind::Motion;
  const bool ca = ma.onlyPlace(c.place_a, motion, c.t);
  const bool cb = mb.onlyPlace(c.place_b, motion, c.t);
  if (ca && cb) return Cardinality::Cardinal;
  return ca || cb ? Cardinality::SemiCardinal : Cardinality::NonCardinal;
}

long long CbsReasoner::heuristic(CbsHeuristic kind, const std::vector<Conflict>& conflicts,
                                 const std::vector<Cardinality>& classes,
                                 const std::function<std::uint32_t(AgentId)>& cnode,
                                 const std::function<Timestep(AgentId)>& cost) {
  if (kind == CbsHeuristic::None) return 0;
  std::vector<std::pair<AgentId, AgentId>> edges;
  for (std::size_t i = 0; i < conflicts.size(); ++i) {
    const Conflict& c = conflicts[i];
    if (classes[i] == Cardinality::Cardinal) {
      edges.push_back({c.a, c.b});
      continue;
    }
    if (kind != CbsHeuristic::Dg) continue;
    const std::uint32_t na = cnode(c.a), nb = cnode(c.b);
    auto [it, added] = dependent_.emplace(std::make_tuple(c.a, na, c.b, nb), false);
    if (added) {
      it->second =
          mddsAlwaysConflict(collisions_, instance_.roadmap(c.a), c.a, mdd(c.a, na, cost(c.a)),
                             instance_.roadmap(c.b), c.b, mdd(c.b, nb, cost(c.b)));
    }
    if (it->second) edges.push_back({c.a, c.b});
  }
  return minimumVertexCover(edges);
}

}  // namespace detail
}  // namespace mrmp
