#include "mrmp/solvers/cbs_heuristic.hpp"

#include <algorithm>
#include <limits>
#include <queue>

#include "mrmp/constraint.hpp"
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
    case CbsHeuristic::Wdg:
      return "wdg";
  }
  return "none";
}

CbsHeuristic parseCbsHeuristic(const std::string& key, const std::string& value) {
  for (const CbsHeuristic h :
       {CbsHeuristic::None, CbsHeuristic::Cg, CbsHeuristic::Dg, CbsHeuristic::Wdg}) {
    if (value == toString(h)) return h;
  }
  throw InputError("parameter '" + key + "': expected none, cg, dg or wdg, got '" + value + "'");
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

// The exact minimum weighted vertex cover of one component: vertices 0..m-1 in search order,
// w[u][v] the edge weights (0: no edge). Decrements `budget` per step; false when it ran out.
class ExactWvc {
 public:
  ExactWvc(const std::vector<std::vector<long long>>& w, std::uint64_t& budget)
      : w_(w), budget_(budget), x_(w.size(), 0) {
    for (const auto& row : w_) top_.push_back(*std::max_element(row.begin(), row.end()));
  }
  bool run(long long& best) {
    best_ = std::numeric_limits<long long>::max();
    if (!search(0, 0)) return false;
    best = best_;
    return true;
  }

 private:
  // The least value vertex v needs given vertices 0..i-1.
  long long low(std::size_t v, std::size_t i) const {
    long long lo = 0;
    for (std::size_t u = 0; u < i; ++u) lo = std::max(lo, w_[u][v] - x_[u]);
    return lo;
  }
  bool search(std::size_t i, long long sum) {
    if (budget_ == 0) return false;
    --budget_;
    if (i == x_.size()) {
      best_ = std::min(best_, sum);
      return true;
    }
    long long rest = 0;  // each later vertex needs at least its low() already
    for (std::size_t v = i + 1; v < x_.size(); ++v) rest += low(v, i);
    // Above its heaviest edge a value helps no edge.
    for (long long x = low(i, i); x <= top_[i]; ++x) {
      if (sum + x + rest >= best_) break;
      x_[i] = x;
      if (!search(i + 1, sum + x)) return false;
    }
    x_[i] = 0;
    return true;
  }

  const std::vector<std::vector<long long>>& w_;
  std::uint64_t& budget_;
  std::vector<long long> x_, top_;
  long long best_ = 0;
};

}  // namespace

long long minimumWeightedVertexCover(
    const std::vector<std::tuple<AgentId, AgentId, long long>>& edges, std::uint64_t budget) {
  // Vertices renumbered, parallel edges merged (the larger weight binds).
  std::map<AgentId, std::uint32_t> index;
  for (const auto& [u, v, w] : edges) {
    if (w <= 0 || u == v) continue;
    index.emplace(u, std::uint32_t(index.size()));
    index.emplace(v, std::uint32_t(index.size()));
  }
  const std::size_t n = index.size();
  std::vector<std::map<std::uint32_t, long long>> adj(n);
  for (const auto& [u, v, w] : edges) {
    if (w <= 0 || u == v) continue;
    const std::uint32_t i = index[u], j = index[v];
    adj[i][j] = std::max(adj[i][j], w);
    adj[j][i] = adj[i][j];
  }
  long long total = 0;
  std::vector<char> seen(n, 0);
  for (std::uint32_t s = 0; s < n; ++s) {
    if (seen[s]) continue;
    // The component of s, breadth first from its vertex of highest degree.
    std::vector<std::uint32_t> comp{s};
    seen[s] = 1;
    for (std::size_t k = 0; k < comp.size(); ++k) {
      for (const auto& [j, w] : adj[comp[k]]) {
        if (!seen[j]) {
          seen[j] = 1;
          comp.push_back(j);
        }
      }
    }
    const std::uint32_t root = *std::max_element(
        comp.begin(), comp.end(),
        [&](std::uint32_t x, std::uint32_t y) { return adj[x].size() < adj[y].size(); });
    std::vector<std::uint32_t> order{root};
    std::vector<char> placed(n, 0);
    placed[root] = 1;
    for (std::size_t k = 0; k < order.size(); ++k) {
      for (const auto& [j, w] : adj[order[k]]) {
        if (!placed[j]) {
          placed[j] = 1;
          order.push_back(j);
        }
      }
    }
    std::vector<std::uint32_t> local(n, 0);
    for (std::uint32_t k = 0; k < order.size(); ++k) local[order[k]] = k;
    std::vector<std::tuple<long long, std::uint32_t, std::uint32_t>> comp_edges;
    std::vector<std::pair<AgentId, AgentId>> plain;
    for (const std::uint32_t i : order) {
      for (const auto& [j, w] : adj[i]) {
        if (local[i] < local[j]) {
          comp_edges.emplace_back(w, local[i], local[j]);
          plain.emplace_back(local[i], local[j]);
        }
      }
    }
    if (order.size() <= kWvcExactVertices) {
      std::vector<std::vector<long long>> w(order.size(), std::vector<long long>(order.size(), 0));
      for (const auto& [wt, i, j] : comp_edges) w[i][j] = w[j][i] = wt;
      std::uint64_t steps = budget;
      long long best = 0;
      if (ExactWvc(w, steps).run(best)) {
        total += best;
        continue;
      }
    }
    // Lower bounds: a matching's weights (disjoint edges need their own x), greedily heaviest
    // first, and the unweighted cover (every weight is at least 1).
    std::sort(comp_edges.rbegin(), comp_edges.rend());
    std::vector<char> matched(order.size(), 0);
    long long matching = 0;
    for (const auto& [wt, i, j] : comp_edges) {
      if (matched[i] || matched[j]) continue;
      matched[i] = matched[j] = 1;
      matching += wt;
    }
    total += std::max(matching, minimumVertexCover(plain, budget));
  }
  return total;
}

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
                         std::function<const DistanceTable&(AgentId)> distances, TableFiller fill,
                         Planner plan)
    : instance_(instance),
      checker_(checker),
      distances_(std::move(distances)),
      fill_(std::move(fill)),
      collisions_(checker),
      plan_(std::move(plan)) {}

const Mdd& CbsReasoner::mdd(AgentId a, std::uint32_t cnode, Timestep cost) {
  // Keyed by the constraint node; rebuilt when the agent's cost there differs (a disjoint
  // split's positive constraint on another agent can raise it below its constraint node).
  auto& slot = mdds_[(std::uint64_t(a) << 32) | cnode];
  if (!slot || slot->cost() != cost) {
    if (slot) mdd_size_ -= slot->size();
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
  if (weights_.size() > (std::size_t(1) << 20)) weights_.clear();
  if (collisions_.size() > (std::size_t(1) << 24)) collisions_.clear();
}

Cardinality CbsReasoner::classify(const Conflict& c, const Mdd& ma, const Mdd& mb) noexcept {
  const bool motion = c.kind == ConflictKind::Motion;
  const bool ca = ma.onlyPlace(c.place_a, motion, c.t);
  const bool cb = mb.onlyPlace(c.place_b, motion, c.t);
  if (ca && cb) return Cardinality::Cardinal;
  return ca || cb ? Cardinality::SemiCardinal : Cardinality::NonCardinal;
}

long long CbsReasoner::pairWeight(AgentId a, std::uint32_t na, AgentId b, std::uint32_t nb,
                                  long long cost) {
  // The cache holds the pair's bound on its least sum of costs, or kNoBound (weight 1).
  constexpr long long kNoBound = -1;
  auto [slot, added] = weights_.emplace(std::make_tuple(a, na, b, nb), kNoBound);
  auto weight = [&] {
    return slot->second == kNoBound ? 1 : std::max<long long>(1, slot->second - cost);
  };
  if (!added || !plan_) return weight();
  // A two-agent CBS under both agents' constraints at na and nb: best first by cost, then the
  // newest node; each node adds one constraint over its parent.
  struct PairNode {
    std::uint32_t parent;
    Constraint constraint;
    Path path[2];
    long long cost;
  };
  const AgentId agent[2] = {a, b};
  const std::uint32_t cnode[2] = {na, nb};
  constexpr auto kRoot = std::uint32_t(-1);
  std::vector<PairNode> nodes;
  auto plan = [&](int k, std::uint32_t parent, const Constraint* extra) {
    const AgentId x = agent[k];
    table_.reset(instance_.agents[x].goal);
    fill_(x, cnode[k], table_);
    if (extra) table_.add(*extra, instance_.roadmap(x));
    for (std::uint32_t i = parent; i != kRoot && i != 0; i = nodes[i].parent) {
      if (nodes[i].constraint.agent == x) table_.add(nodes[i].constraint, instance_.roadmap(x));
    }
    return plan_(x, table_);
  };
  auto firstConflict = [&](const Path& pa, const Path& pb, Conflict& out) {
    PathCursor ca(instance_.roadmap(a), pa), cb(instance_.roadmap(b), pb);
    const Timestep horizon = std::max(endTime(pa), endTime(pb));
    for (Timestep t = 0; t <= horizon; ++t) {
      const Place x = ca.stateAt(t), y = cb.stateAt(t);
      if (collisions_.collide(a, x, b, y, false)) {
        out = Conflict{ConflictKind::Vertex, t, a, b, x, y};
        return true;
      }
      if (t == horizon) break;
      const Place mx = ca.motionAt(t), my = cb.motionAt(t);
      if (collisions_.collide(a, mx, b, my, true)) {
        out = Conflict{ConflictKind::Motion, t, a, b, mx, my};
        return true;
      }
    }
    return false;
  };
  LowLevelResult ra = plan(0, kRoot, nullptr), rb = plan(1, kRoot, nullptr);
  if (ra.status != LowLevelStatus::Found || rb.status != LowLevelStatus::Found) return 1;
  const long long base = arrivalTime(ra.path) + arrivalTime(rb.path);
  nodes.push_back(PairNode{kRoot, Constraint{}, {std::move(ra.path), std::move(rb.path)}, base});
  using Entry = std::pair<long long, std::int64_t>;  // cost, -id: least cost, then newest
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  open.push({base, 0});
  // The open list running empty (no solution below the node at all) leaves kNoBound: weight 1.
  for (std::uint64_t expanded = 0; !open.empty(); ++expanded) {
    const auto [least, minus_id] = open.top();
    if (expanded == pair_nodes_) {  // every solution of the pair costs at least `least`
      slot->second = least;
      break;
    }
    open.pop();
    const auto id = std::uint32_t(-minus_id);
    Conflict c;
    if (!firstConflict(nodes[id].path[0], nodes[id].path[1], c)) {
      slot->second = least;
      break;
    }
    const bool motion = c.kind == ConflictKind::Motion;
    for (int k = 0; k < 2; ++k) {
      const Constraint con = constraintFor(agent[k], k == 0 ? c.place_a : c.place_b, motion, c.t,
                                           instance_.roadmap(agent[k]));
      LowLevelResult r = plan(k, id, &con);
      if (r.status == LowLevelStatus::NoPath) continue;
      if (r.status != LowLevelStatus::Found) return 1;  // cut: no bound (kNoBound stays)
      PairNode child{id, con, {nodes[id].path[0], nodes[id].path[1]}, 0};
      child.path[k] = std::move(r.path);
      child.cost = arrivalTime(child.path[0]) + arrivalTime(child.path[1]);
      nodes.push_back(std::move(child));
      open.push({nodes.back().cost, -std::int64_t(nodes.size() - 1)});
    }
  }
  return weight();
}

long long CbsReasoner::heuristic(CbsHeuristic kind, const std::vector<Conflict>& conflicts,
                                 const std::vector<Cardinality>& classes,
                                 const std::function<std::uint32_t(AgentId)>& cnode,
                                 const std::function<Timestep(AgentId)>& cost) {
  if (kind == CbsHeuristic::None) return 0;
  if (kind == CbsHeuristic::Wdg) {
    std::vector<std::tuple<AgentId, AgentId, long long>> weighted;
    for (std::size_t i = 0; i < conflicts.size(); ++i) {
      const Conflict& c = conflicts[i];
      const std::uint32_t na = cnode(c.a), nb = cnode(c.b);
      if (classes[i] != Cardinality::Cardinal) {
        auto [it, added] =
            dependent_.emplace(std::make_tuple(c.a, na, cost(c.a), c.b, nb, cost(c.b)), false);
        if (added) {
          it->second =
              mddsAlwaysConflict(collisions_, instance_.roadmap(c.a), c.a, mdd(c.a, na, cost(c.a)),
                                 instance_.roadmap(c.b), c.b, mdd(c.b, nb, cost(c.b)));
        }
        if (!it->second) continue;
      }
      weighted.emplace_back(c.a, c.b, pairWeight(c.a, na, c.b, nb, cost(c.a) + cost(c.b)));
    }
    return minimumWeightedVertexCover(weighted);
  }
  std::vector<std::pair<AgentId, AgentId>> edges;
  for (std::size_t i = 0; i < conflicts.size(); ++i) {
    const Conflict& c = conflicts[i];
    if (classes[i] == Cardinality::Cardinal) {
      edges.push_back({c.a, c.b});
      continue;
    }
    if (kind != CbsHeuristic::Dg) continue;
    const std::uint32_t na = cnode(c.a), nb = cnode(c.b);
    auto [it, added] =
        dependent_.emplace(std::make_tuple(c.a, na, cost(c.a), c.b, nb, cost(c.b)), false);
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
