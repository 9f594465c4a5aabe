// RoadmapConflictChecker: the robot types of an instance, the budget check, the tables of every
// pair of types (roadmap_conflict_places, _tables and _pairs build them) and the queries on them.

#include "mrmp/envs/roadmap_conflict_checker.hpp"

#include <algorithm>
#include <limits>
#include <thread>
#include <utility>

#include "mrmp/envs/roadmap_conflict_places.hpp"
#include "mrmp/envs/roadmap_conflict_tables.hpp"
#include "mrmp/error.hpp"

namespace mrmp {

using detail::ConflictTable;
using detail::RoadmapPlaces;

RoadmapConflictChecker::RoadmapConflictChecker(const Instance& instance,
                                               std::vector<std::shared_ptr<const RobotBody>> bodies,
                                               EdgeCheck edge_check, const Termination* termination,
                                               const BuildBudget& budget,
                                               const RoadmapConflictOptions& options) {
  if (bodies.size() != instance.size()) {
    throw InputError("conflict checker: one robot body per agent expected");
  }
  type_of_.resize(instance.size());
  for (AgentId a = 0; a < instance.size(); ++a) {
    const Roadmap* r = instance.agents[a].roadmap.get();
    if (!r) throw InputError("conflict checker: " + instance.describe(a) + " has no roadmap");
    if (!bodies[a]) throw InputError("conflict checker: " + instance.describe(a) + " has no body");
    auto it = std::find_if(types_.begin(), types_.end(), [&](const auto& t) {
      return t->roadmap == r && t->body == bodies[a].get();
    });
    if (it == types_.end()) {
      auto t = std::make_unique<RoadmapPlaces>();
      t->roadmap = r;
      t->body = bodies[a].get();
      types_.push_back(std::move(t));
      it = types_.end() - 1;
    }
    type_of_[a] = int(it - types_.begin());
  }

  // Every place costs a few hundred bytes before any table entry: count them first.
  std::uint64_t places = 0;
  for (const auto& t : types_) {
    const Roadmap& r = *t->roadmap;
    std::uint64_t steps = 0;
    for (EdgeId e = 0; e < r.numEdges(); ++e) steps += r.duration(e);
    if (r.numVertices() + steps >= std::numeric_limits<std::uint32_t>::max()) {
      throw InputError("conflict checker: a roadmap has more than 2^32 places");
    }
    places += 2 * (r.numVertices() + steps) - r.numEdges();
  }
  if (places > budget.max_vertices) {
    const std::string of_types =
        types_.size() == 1 ? "the roadmap" : std::to_string(types_.size()) + " roadmaps";
    throw BudgetError("conflict tables: " + groupThousands(places) +
                      " places (vertices and edge timesteps of " + of_types +
                      "), over the budget of " + groupThousands(budget.max_vertices));
  }

  for (const auto& t : types_) detail::enumeratePlaces(*t, edge_check, termination);

  // Conflict tables of every unordered pair of types; the other order is the transpose.
  const unsigned threads =
      options.threads > 0 ? options.threads : std::max(1u, std::thread::hardware_concurrency());
  const std::size_t nt = types_.size();
  tables_.resize(nt * nt);
  for (std::size_t ta = 0; ta < nt; ++ta) {
    for (std::size_t tb = ta; tb < nt; ++tb) {
      auto table = std::make_unique<ConflictTable>();
      auto flipped = std::make_unique<ConflictTable>();
      detail::buildConflictTables(*types_[ta], *types_[tb], edge_check, threads, termination,
                                  *table, *flipped);
      tables_[ta * nt + tb] = std::move(table);
      if (ta != tb) tables_[tb * nt + ta] = std::move(flipped);
    }
  }
}

RoadmapConflictChecker::~RoadmapConflictChecker() = default;

std::size_t RoadmapConflictChecker::tableEntries() const noexcept {
  std::size_t n = 0;
  for (const auto& t : tables_) n += t->state_hits.size() + t->motion_hits.size();
  return n;
}

const ConflictTable& RoadmapConflictChecker::table(AgentId a, AgentId b) const {
  return *tables_[std::size_t(type_of_[a]) * types_.size() + type_of_[b]];
}

bool RoadmapConflictChecker::statesHit(AgentId a, const Place& x, AgentId b, const Place& y) const {
  const ConflictTable& t = table(a, b);
  return ConflictTable::contains(t.state_offsets, t.state_hits, types_[type_of_[a]]->stateIndex(x),
                                 types_[type_of_[b]]->stateIndex(y));
}

bool RoadmapConflictChecker::motionsHit(AgentId a, const Place& x, AgentId b,
                                        const Place& y) const {
  const ConflictTable& t = table(a, b);
  return ConflictTable::contains(t.motion_offsets, t.motion_hits,
                                 types_[type_of_[a]]->motionIndex(x),
                                 types_[type_of_[b]]->motionIndex(y));
}

std::optional<Conflict> RoadmapConflictChecker::firstConflict(const Solution& solution) const {
  const auto n = static_cast<AgentId>(solution.size());
  Timestep horizon = 0;
  for (const Path& p : solution) horizon = std::max(horizon, endTime(p));
  std::vector<PathCursor> cursors;
  cursors.reserve(n);
  for (AgentId a = 0; a < n; ++a) cursors.emplace_back(*types_[type_of_[a]]->roadmap, solution[a]);
  std::vector<Place> now(n);
  for (Timestep t = 0; t <= horizon; ++t) {
    for (AgentId a = 0; a < n; ++a) now[a] = cursors[a].stateAt(t);
    for (AgentId a = 0; a < n; ++a) {
      for (AgentId b = a + 1; b < n; ++b) {
        if (statesHit(a, now[a], b, now[b])) {
          return Conflict{ConflictKind::Vertex, t, a, b, now[a], now[b]};
        }
      }
    }
    if (t == horizon) break;
    for (AgentId a = 0; a < n; ++a) now[a] = cursors[a].motionAt(t);
    for (AgentId a = 0; a < n; ++a) {
      for (AgentId b = a + 1; b < n; ++b) {
        if (motionsHit(a, now[a], b, now[b])) {
          return Conflict{ConflictKind::Motion, t, a, b, now[a], now[b]};
        }
      }
    }
  }
  return std::nullopt;
}

void RoadmapConflictChecker::conflictsWith(const Solution& solution, AgentId a, const Path& path_a,
                                           std::vector<Conflict>& out) const {
  for (AgentId b = 0; b < solution.size(); ++b) {
    if (b == a) continue;
    const AgentId lo = std::min(a, b), hi = std::max(a, b);
    const Path& plo = lo == a ? path_a : solution[b];
    const Path& phi = lo == a ? solution[b] : path_a;
    PathCursor clo(*types_[type_of_[lo]]->roadmap, plo), chi(*types_[type_of_[hi]]->roadmap, phi);
    const Timestep horizon = std::max(endTime(plo), endTime(phi));
    for (Timestep t = 0; t <= horizon; ++t) {
      const Place x = clo.stateAt(t), y = chi.stateAt(t);
      if (statesHit(lo, x, hi, y)) {
        out.push_back(Conflict{ConflictKind::Vertex, t, lo, hi, x, y});
        break;
      }
      if (t == horizon) break;
      const Place mx = clo.motionAt(t), my = chi.motionAt(t);
      if (motionsHit(lo, mx, hi, my)) {
        out.push_back(Conflict{ConflictKind::Motion, t, lo, hi, mx, my});
        break;
      }
    }
  }
}

bool RoadmapConflictChecker::pathsConflict(AgentId a, const Path& pa, AgentId b,
                                           const Path& pb) const {
  PathCursor ca(*types_[type_of_[a]]->roadmap, pa), cb(*types_[type_of_[b]]->roadmap, pb);
  const Timestep horizon = std::max(endTime(pa), endTime(pb));
  for (Timestep t = 0; t <= horizon; ++t) {
    if (statesHit(a, ca.stateAt(t), b, cb.stateAt(t))) return true;
    if (t < horizon && motionsHit(a, ca.motionAt(t), b, cb.motionAt(t))) return true;
  }
  return false;
}

void RoadmapConflictChecker::conflictingStates(AgentId self, const Place& place, AgentId other,
                                               std::vector<Place>& out) const {
  const ConflictTable& t = table(self, other);
  const std::uint32_t row = types_[type_of_[self]]->stateIndex(place);
  const RoadmapPlaces& o = *types_[type_of_[other]];
  for (std::uint32_t i = t.state_offsets[row]; i < t.state_offsets[row + 1]; ++i) {
    out.push_back(o.state_place[t.state_hits[i]]);
  }
}

void RoadmapConflictChecker::conflictingMotions(AgentId self, const Place& motion, AgentId other,
                                                std::vector<Place>& out) const {
  const ConflictTable& t = table(self, other);
  const std::uint32_t row = types_[type_of_[self]]->motionIndex(motion);
  const RoadmapPlaces& o = *types_[type_of_[other]];
  for (std::uint32_t i = t.motion_offsets[row]; i < t.motion_offsets[row + 1]; ++i) {
    out.push_back(o.motion_place[t.motion_hits[i]]);
  }
}

}  // namespace mrmp
