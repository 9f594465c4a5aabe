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

// The places of b that collide with a's place, cached per place of a.
class CollisionCache {
 public:
  CollisionCache(const ConflictChecker& checker, AgentId a, AgentId b, bool motions)
      : checker_(checker), a_(a), b_(b), motions_(motions) {}
  bool collide(const Place& pa, const Place& pb) {
    auto it = hits_.find(placeKey(pa));
    if (it == hits_.end()) {
      std::vector<Place> out;
      if (motions_) {
        checker_.conflictingMotions(a_, pa, b_, out);
      } else {
        checker_.conflictingStates(a_, pa, b_, out);
      }
      std::vector<std::uint64_t> keys;
      for (const Place& p : out) keys.push_back(placeKey(p));
      std::sort(keys.begin(), keys.end());
      it = hits_.emplace(placeKey(pa), std::move(keys)).first;
    }
    return std::binary_search(it->second.begin(), it->second.end(), placeKey(pb));
  }

 private:
  const ConflictChecker& checker_;
  AgentId a_, b_;
  bool motions_;
  std::unordered_map<std::uint64_t, std::vector<std::uint64_t>> hits_;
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

bool mddsAlwaysConflict(const ConflictChecker& checker, const Roadmap& roadmap_a, AgentId a,
                        const Mdd& ma, const Roadmap& roadmap_b, AgentId b, const Mdd& mb,
                        std::uint64_t budget) {
  if (ma.empty() || mb.empty()) return false;
  const UnitSteps ua(roadmap_a, ma), ub(roadmap_b, mb);
  CollisionCache states(checker, a, b, false), motions(checker, a, b, true);
  const Timestep horizon = std::max(ma.cost(), mb.cost());
  std::vector<std::pair<std::uint32_t, std::uint32_t>> level, next;
  if (!states.collide(ua.place[0], ub.place[0])) level.push_back({0, 0});
  FlatMap64 seen;
  for (Timestep t = 0; t < horizon && !level.empty(); ++t) {
    next.clear();
    seen.clear();
    for (const auto& [pa, pb] : level) {
      for (const UnitSteps::Move& x : ua.moves[pa]) {
        for (const UnitSteps::Move& y : ub.moves[pb]) {
          if (budget == 0) return false;
          --budget;
          if (motions.collide(x.motion, y.motion)) continue;
          if (!seen.insert((std::uint64_t(x.next) << 32) | y.next, 0).second) continue;
          if (states.collide(ua.place[x.next], ub.place[y.next])) continue;
          next.push_back({x.next, y.next});
        }
      }
    }
    level.swap(next);
  }
  // Every position reached at the horizon is both goals: the MDDs end there.
  return level.empty();
}

CbsReasoner::CbsReasoner(const Instance& instance, const ConflictChecker& checker,
                         std::function<const DistanceTable&(AgentId)> distances, TableFiller fill)
    : instance_(instance),
      checker_(checker),
      distances_(std::move(distances)),
      fill_(std::move(fill)) {}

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
          mddsAlwaysConflict(checker_, instance_.roadmap(c.a), c.a, mdd(c.a, na, cost(c.a)),
                             instance_.roadmap(c.b), c.b, mdd(c.b, nb, cost(c.b)));
    }
    if (it->second) edges.push_back({c.a, c.b});
  }
  return minimumVertexCover(edges);
}

}  // namespace detail
}  // namespace mrmp
