#include "mrmp/solvers/corridor_reasoning.hpp"

#include <algorithm>
#include <map>
#include <tuple>
#include <utility>

namespace mrmp::detail {

namespace {

// The distinct neighbours of v other than v itself, when there are exactly two and both lead
// back to v by an edge; otherwise {kNoVertex, kNoVertex}.
std::pair<VertexId, VertexId> twoNeighbours(const Roadmap& r, VertexId v) {
  VertexId n[2] = {kNoVertex, kNoVertex};
  int count = 0;
  for (EdgeId e = r.edgesBegin(v); e != r.edgesEnd(v); ++e) {
    const VertexId w = r.target(e);
    if (w == v || w == n[0] || w == n[1]) continue;
    if (count == 2) return {kNoVertex, kNoVertex};
    n[count++] = w;
  }
  if (count != 2 || r.findEdge(n[0], v) == kNoEdge || r.findEdge(n[1], v) == kNoEdge) {
    return {kNoVertex, kNoVertex};
  }
  return {n[0], n[1]};
}

bool unitBothWays(const Roadmap& r, VertexId u, VertexId v) {
  const EdgeId e = r.findEdge(u, v), back = r.findEdge(v, u);
  return e != kNoEdge && back != kNoEdge && r.duration(e) == 1 && r.duration(back) == 1;
}

}  // namespace

CorridorMap::CorridorMap(const Roadmap& roadmap) : corridor_of_(roadmap.numVertices(), kNone) {
  const auto n = VertexId(roadmap.numVertices());
  std::vector<std::pair<VertexId, VertexId>> nb(n);
  std::vector<char> interior(n, 0), seen(n, 0);
  for (VertexId v = 0; v < n; ++v) {
    nb[v] = twoNeighbours(roadmap, v);
    interior[v] = nb[v].first != kNoVertex;
  }
  std::vector<VertexId> side[2];
  for (VertexId v = 0; v < n; ++v) {
    if (!interior[v] || seen[v]) continue;
    seen[v] = 1;
    // Walk both ways from v along interior vertices; a walk that comes back to v is a ring.
    VertexId end[2] = {kNoVertex, kNoVertex};
    bool ring = false;
    for (int s = 0; s < 2; ++s) {
      side[s].clear();
      VertexId prev = v, cur = s == 0 ? nb[v].first : nb[v].second;
      while (interior[cur] && cur != v && !seen[cur]) {
        seen[cur] = 1;
        side[s].push_back(cur);
        const VertexId next = nb[cur].first == prev ? nb[cur].second : nb[cur].first;
        prev = cur;
        cur = next;
      }
      if (interior[cur]) {
        ring = true;
        break;
      }
      end[s] = cur;
    }
    if (ring || end[0] == end[1]) continue;
    Corridor c;
    c.chain.assign(side[0].rbegin(), side[0].rend());
    c.chain.push_back(v);
    c.chain.insert(c.chain.end(), side[1].begin(), side[1].end());
    c.end[0] = end[0];
    c.end[1] = end[1];
    VertexId prev = c.end[0];
    for (VertexId w : c.chain) {
      c.unit = c.unit && unitBothWays(roadmap, prev, w);
      prev = w;
    }
    c.unit = c.unit && unitBothWays(roadmap, prev, c.end[1]);
    const auto id = std::uint32_t(corridors_.size());
    for (VertexId w : c.chain) corridor_of_[w] = id;
    corridors_.push_back(std::move(c));
  }
}

struct CorridorReasoner::RoadmapCorridors {
  explicit RoadmapCorridors(const Roadmap& r) : map(r) {}
  CorridorMap map;
  std::map<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>, bool> point_ok;
  std::unordered_map<VertexId, std::unique_ptr<DistanceTable>> distances;  // to corridor ends
};

CorridorReasoner::CorridorReasoner(const Instance& instance, const ConflictChecker& conflicts)
    : instance_(instance), conflicts_(conflicts) {}

CorridorReasoner::~CorridorReasoner() = default;

CorridorReasoner::RoadmapCorridors& CorridorReasoner::corridorsOf(const Roadmap& roadmap) {
  auto& slot = by_roadmap_[&roadmap];
  if (!slot) slot = std::make_unique<RoadmapCorridors>(roadmap);
  return *slot;
}

bool CorridorReasoner::pointConflicts(RoadmapCorridors& rc, std::uint32_t id, AgentId a,
                                      AgentId b) {
  const auto key = std::make_tuple(id, conflicts_.robotType(a), conflicts_.robotType(b));
  if (auto it = rc.point_ok.find(key); it != rc.point_ok.end()) return it->second;
  const Roadmap& r = instance_.roadmap(a);
  const CorridorMap::Corridor& c = rc.map.corridor(id);
  std::vector<VertexId> line;
  line.push_back(c.end[0]);
  line.insert(line.end(), c.chain.begin(), c.chain.end());
  line.push_back(c.end[1]);
  std::vector<Place> out;
  auto contains = [&](const Place& p) { return std::find(out.begin(), out.end(), p) != out.end(); };
  bool ok = true;
  for (std::size_t i = 0; ok && i < line.size(); ++i) {
    out.clear();
    conflicts_.conflictingStates(a, vertexPlace(line[i]), b, out);
    ok = contains(vertexPlace(line[i]));
    if (!ok || i + 1 == line.size()) continue;
    // Swapping along the edge, both ways.
    for (int dir = 0; ok && dir < 2; ++dir) {
      const VertexId u = dir == 0 ? line[i] : line[i + 1], v = dir == 0 ? line[i + 1] : line[i];
      out.clear();
      conflicts_.conflictingMotions(a, Place{u, r.findEdge(u, v), 0}, b, out);
      ok = contains(Place{v, r.findEdge(v, u), 0});
    }
  }
  rc.point_ok.emplace(key, ok);
  return ok;
}

const DistanceTable& CorridorReasoner::distancesTo(RoadmapCorridors& rc, const Roadmap& roadmap,
                                                   VertexId target) {
  auto& slot = rc.distances[target];
  if (!slot) {
    // Bounded memory on large roadmaps: forget every table past a budget of entries.
    if ((rc.distances.size() - 1) * roadmap.numVertices() > kDistanceEntries) {
      rc.distances.clear();
      return distancesTo(rc, roadmap, target);
    }
    slot = std::make_unique<DistanceTable>(roadmap, target);
  }
  return *slot;
}

Timestep CorridorReasoner::travelTime(RoadmapCorridors& rc, AgentId a, VertexId target,
                                      std::uint32_t avoid, const AddConstraints& add,
                                      const Termination& termination) {
  const Roadmap& r = instance_.roadmap(a);
  const VertexId start = instance_.agents[a].start;
  const DistanceTable& dist = distancesTo(rc, r, target);
  // No goal of its own: the search ends at the first state at `target` that the constraints
  // allow, whatever they say of later times.
  table_.reset(kNoVertex);
  add(a, table_);
  if (avoid != CorridorMap::kNone) {
    for (VertexId w : rc.map.corridor(avoid).chain) table_.forbidVertexFrom(w, 0);
  }
  const LowLevelResult res = astar_.search(r, start, dist, table_, termination);
  if (res.status == LowLevelStatus::Found) return arrivalTime(res.path);
  if (res.status == LowLevelStatus::NoPath) return kNever;
  return dist[start];  // cut short: the distance ignoring everything is still a lower bound
}

std::uint32_t CorridorReasoner::corridorAt(const RoadmapCorridors& rc, const Roadmap& roadmap,
                                           const Place& place) const noexcept {
  if (place.atVertex()) return rc.map.corridorOf(place.vertex);
  const std::uint32_t from = rc.map.corridorOf(roadmap.source(place.edge));
  return from != CorridorMap::kNone ? from : rc.map.corridorOf(roadmap.target(place.edge));
}

namespace {

// The time of the first step of `path` at v, or kNever.
Timestep firstVisit(const Path& path, VertexId v) {
  for (const PathStep& s : path) {
    if (s.vertex == v) return s.time;
  }
  return kNever;
}

}  // namespace

std::uint32_t CorridorReasoner::corridorOfConflict(const Conflict& conflict) {
  const AgentId a = conflict.a, b = conflict.b;
  const Roadmap& roadmap = instance_.roadmap(a);
  if (&instance_.roadmap(b) != &roadmap) return CorridorMap::kNone;
  RoadmapCorridors& rc = corridorsOf(roadmap);
  // One place inside a corridor, the other inside it or at one of its ends (with footprints,
  // an agent at an end may already collide with one inside).
  std::uint32_t id = corridorAt(rc, roadmap, conflict.place_a);
  const Place* other = &conflict.place_b;
  if (id == CorridorMap::kNone) {
    id = corridorAt(rc, roadmap, conflict.place_b);
    other = &conflict.place_a;
  }
  if (id == CorridorMap::kNone) return CorridorMap::kNone;
  const CorridorMap::Corridor& c = rc.map.corridor(id);
  auto touches = [&](VertexId v) {
    return rc.map.corridorOf(v) == id || v == c.end[0] || v == c.end[1];
  };
  if (other->atVertex()
          ? !touches(other->vertex)
          : !touches(roadmap.source(other->edge)) && !touches(roadmap.target(other->edge))) {
    return CorridorMap::kNone;
  }
  if (!c.unit || !pointConflicts(rc, id, a, b)) return CorridorMap::kNone;
  const VertexId start_a = instance_.agents[a].start, start_b = instance_.agents[b].start;
  if (rc.map.corridorOf(start_a) == id || rc.map.corridorOf(start_b) == id) {
    return CorridorMap::kNone;
  }
  return id;
}

bool CorridorReasoner::inCorridor(const Conflict& conflict) {
  return corridorOfConflict(conflict) != CorridorMap::kNone;
}

std::optional<std::array<Constraint, 2>> CorridorReasoner::branches(
    const Conflict& conflict, const Solution& solution, const AddConstraints& add,
    const Termination& termination) {
  const std::uint32_t id = corridorOfConflict(conflict);
  if (id == CorridorMap::kNone) return std::nullopt;
  const AgentId a = conflict.a, b = conflict.b;
  RoadmapCorridors& rc = corridorsOf(instance_.roadmap(a));
  const CorridorMap::Corridor& c = rc.map.corridor(id);
  const VertexId start_a = instance_.agents[a].start, start_b = instance_.agents[b].start;
  const long long length = c.length();
  for (int o = 0; o < 2; ++o) {
    // a crosses from x to y, b from y to x.
    const VertexId x = c.end[o], y = c.end[1 - o];
    if (start_a == y || start_b == x) continue;
    const Timestep visit_a = firstVisit(solution[a], y), visit_b = firstVisit(solution[b], x);
    if (visit_a == kNever || visit_b == kNever) continue;
    const long long ta = travelTime(rc, a, y, CorridorMap::kNone, add, termination);
    const long long tb = travelTime(rc, b, x, CorridorMap::kNone, add, termination);
    const long long ta_around = travelTime(rc, a, y, id, add, termination);
    const long long tb_around = travelTime(rc, b, x, id, add, termination);
    const long long bound_a = std::min(ta_around - 1, tb + length);
    const long long bound_b = std::min(tb_around - 1, ta + length);
    if (visit_a > bound_a || visit_b > bound_b) continue;
    return std::array<Constraint, 2>{Constraint{a, ConstraintKind::Range, y, y, Timestep(bound_a)},
                                     Constraint{b, ConstraintKind::Range, x, x, Timestep(bound_b)}};
  }
  return std::nullopt;
}

}  // namespace mrmp::detail
