#include "mrmp/envs/roadmap_conflict_checker.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <numeric>
#include <system_error>
#include <thread>
#include <unordered_map>
#include <utility>

#include "mrmp/geometry/swept.hpp"
#include "mrmp/error.hpp"

namespace mrmp {

// One robot type: a roadmap and a body, with its places enumerated.
struct RoadmapConflictChecker::Type {
  const Roadmap* roadmap = nullptr;
  const RobotBody* body = nullptr;
  // State indices: vertices, then the interior points of each edge (k = 1..d-1).
  std::vector<std::uint32_t> interior_offset;  // per edge
  // Motion indices: waits, then the sub-steps of each edge (k = 0..d-1).
  std::vector<std::uint32_t> step_offset;  // per edge
  std::uint32_t num_states = 0, num_motions = 0;
  std::vector<Place> state_place, motion_place;  // index -> place
  std::vector<Pose2> state_pose;                 // index -> pose
  std::vector<Pose2> motion_from, motion_mid, motion_to;
  // The state whose pose is exactly a motion's start (end), or kNoState.
  std::vector<std::uint32_t> from_state, to_state;

  std::uint32_t stateIndex(const Place& p) const {
    return p.atVertex() ? p.vertex : interior_offset[p.edge] + std::uint32_t(p.step - 1);
  }
  std::uint32_t motionIndex(const Place& p) const {
    return p.atVertex() ? p.vertex : step_offset[p.edge] + std::uint32_t(p.step);
  }
  // Configuration of place p at fraction `frac` of its timestep (0 for states).
  std::vector<double> config(const Place& p, double frac) const {
    std::vector<double> c(roadmap->dimension());
    if (p.atVertex()) {
      std::copy(roadmap->config(p.vertex), roadmap->config(p.vertex) + c.size(), c.begin());
    } else {
      roadmap->interpolate(p.edge, (p.step + frac) / roadmap->duration(p.edge), c.data());
    }
    return c;
  }
};

// Conflicts of one ordered pair of types, as compressed sorted rows.
struct RoadmapConflictChecker::Table {
  std::vector<std::uint32_t> state_offsets, state_hits;
  std::vector<std::uint32_t> motion_offsets, motion_hits;

  static bool contains(const std::vector<std::uint32_t>& offsets,
                       const std::vector<std::uint32_t>& hits, std::uint32_t row,
                       std::uint32_t col) {
    const auto first = hits.begin() + offsets[row];
    const auto last = hits.begin() + offsets[row + 1];
    return std::binary_search(first, last, col);
  }
};

namespace {

// Bounding disc of a place: centre and radius (robot radius, plus half the sweep for motions).
struct Disc {
  double x, y, r;
};

constexpr const char* kStep = "conflict tables";

constexpr std::uint32_t kNoState = std::numeric_limits<std::uint32_t>::max();

bool samePose(const Pose2& a, const Pose2& b) { return a.x == b.x && a.y == b.y && a.yaw == b.yaw; }

// Rows handed to a thread at a time, between two termination checks.
constexpr std::uint32_t kRowBlock = 8;

// Uniform grid over a list of discs, for the discs of the list that overlap a given disc.
class DiscGrid {
 public:
  // Cells fit the largest disc of both lists, so overlapping discs are in neighbouring cells.
  DiscGrid(const std::vector<Disc>& as, const std::vector<Disc>& bs) : bs_(bs) {
    for (const Disc& d : as) cell_ = std::max(cell_, 2 * d.r);
    for (const Disc& d : bs) cell_ = std::max(cell_, 2 * d.r);
    for (std::uint32_t j = 0; j < bs.size(); ++j) cells_[key(bs[j].x, bs[j].y)].push_back(j);
  }

  // Calls f(j) for every disc j of the list that overlaps (or touches) `a`.
  template <class F>
  void forOverlapping(const Disc& a, F&& f) const {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const auto it = cells_.find(key(a.x + dx * cell_, a.y + dy * cell_));
        if (it == cells_.end()) continue;
        for (std::uint32_t j : it->second) {
          const Disc& b = bs_[j];
          const double reach = a.r + b.r;
          if ((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) <= reach * reach) f(j);
        }
      }
    }
  }

 private:
  std::uint64_t key(double x, double y) const {
    const auto ix = std::int64_t(std::floor(x / cell_)), iy = std::int64_t(std::floor(y / cell_));
    return (std::uint64_t(ix) << 32) ^ std::uint64_t(std::uint32_t(iy));
  }

  const std::vector<Disc>& bs_;
  double cell_ = 1e-9;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells_;
};

// A conflict between place i of one type and place j of the other.
using Hit = std::pair<std::uint32_t, std::uint32_t>;

// Calls row(i, hits) for every row i < rows on up to `threads` threads, each appending to a list
// of its own; returns the lists. The first exception of any thread (Interrupted included) stops
// the others and is rethrown.
template <class F>
std::vector<std::vector<Hit>> parallelRows(std::uint32_t rows, unsigned threads,
                                           const Termination* termination, const F& row) {
  threads = std::max(1u, std::min(threads, rows / kRowBlock + 1));
  std::vector<std::vector<Hit>> hits(threads);
  std::atomic<std::uint32_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex mutex;
  std::exception_ptr error;
  auto work = [&](unsigned t) {
    try {
      while (!failed.load(std::memory_order_relaxed)) {
        const std::uint32_t begin = next.fetch_add(kRowBlock);
        if (begin >= rows) return;
        throwIfStopped(termination, kStep);
        const std::uint32_t end = std::min(rows, begin + kRowBlock);
        for (std::uint32_t i = begin; i < end; ++i) row(i, hits[t]);
      }
    } catch (...) {
      const std::lock_guard<std::mutex> lock(mutex);
      if (!error) error = std::current_exception();
      failed = true;
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) {
    try {
      pool.emplace_back(work, t);
    } catch (const std::system_error&) {
      break;  // no more threads to be had: the others share the rows
    }
  }
  work(0);
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return hits;
}

// Rows of both orders from the hits (for one type with itself: `same`, rows only).
void addHits(const std::vector<std::vector<Hit>>& hits, bool same,
             std::vector<std::vector<std::uint32_t>>& rows,
             std::vector<std::vector<std::uint32_t>>& cols) {
  for (const auto& list : hits) {
    for (const auto& [i, j] : list) {
      rows[i].push_back(j);
      (same ? rows[j] : cols[j]).push_back(i);
    }
  }
}

void toRows(std::vector<std::vector<std::uint32_t>>& rows, std::vector<std::uint32_t>& offsets,
            std::vector<std::uint32_t>& hits) {
  offsets.assign(rows.size() + 1, 0);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    std::sort(rows[i].begin(), rows[i].end());
    rows[i].erase(std::unique(rows[i].begin(), rows[i].end()), rows[i].end());
    offsets[i + 1] = offsets[i] + std::uint32_t(rows[i].size());
  }
  hits.clear();
  hits.reserve(offsets.back());
  for (auto& r : rows) hits.insert(hits.end(), r.begin(), r.end());
}

}  // namespace

RoadmapConflictChecker::RoadmapConflictChecker(const Instance& instance,
                                               std::vector<std::shared_ptr<const RobotBody>> bodies,
                                               EdgeCheck edge_check, const Termination* termination,
                                               const BuildBudget& budget,
                                               const RoadmapConflictOptions& options)
    : edge_check_(edge_check) {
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
      auto t = std::make_unique<Type>();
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

  // Enumerate the places of every type, with their bounding discs.
  std::vector<std::vector<Disc>> state_discs(types_.size()), motion_discs(types_.size());
  for (std::size_t ti = 0; ti < types_.size(); ++ti) {
    throwIfStopped(termination, kStep);
    Type& t = *types_[ti];
    const Roadmap& r = *t.roadmap;
    const auto nv = std::uint32_t(r.numVertices());
    t.interior_offset.resize(r.numEdges());
    t.step_offset.resize(r.numEdges());
    std::uint32_t interior = nv, steps = nv;
    for (EdgeId e = 0; e < r.numEdges(); ++e) {
      t.interior_offset[e] = interior;
      t.step_offset[e] = steps;
      interior += std::uint32_t(r.duration(e) - 1);
      steps += std::uint32_t(r.duration(e));
    }
    t.num_states = interior;
    t.num_motions = steps;
    t.state_place.resize(interior);
    t.motion_place.resize(steps);
    for (VertexId v = 0; v < nv; ++v) t.state_place[v] = t.motion_place[v] = vertexPlace(v);
    for (EdgeId e = 0; e < r.numEdges(); ++e) {
      for (Timestep k = 1; k < r.duration(e); ++k) {
        t.state_place[t.interior_offset[e] + k - 1] = Place{r.source(e), e, k};
      }
      for (Timestep k = 0; k < r.duration(e); ++k) {
        t.motion_place[t.step_offset[e] + k] = Place{r.source(e), e, k};
      }
    }
    const double radius = t.body->radius();
    // The state at the start (end: 1) of motion p, when its pose is exactly the one sweptCollide
    // tests there (`pose`, interpolated).
    auto stateAt = [&](const Place& p, int end, const Pose2& pose) {
      Place q = p;
      if (!p.atVertex()) {
        q.step += end;
        if (q.step == 0) {
          q = vertexPlace(r.source(p.edge));
        } else if (q.step == r.duration(p.edge)) {
          q = vertexPlace(r.target(p.edge));
        }
      }
      const std::uint32_t s = t.stateIndex(q);
      return samePose(t.state_pose[s], pose) ? s : kNoState;
    };
    for (const Place& p : t.state_place) {
      if ((t.state_pose.size() & 0xffff) == 0) throwIfStopped(termination, kStep);
      t.state_pose.push_back(t.body->pose(t.config(p, 0.0).data()));
      state_discs[ti].push_back({t.state_pose.back().x, t.state_pose.back().y, radius});
    }
    for (const Place& p : t.motion_place) {
      if ((t.motion_from.size() & 0xffff) == 0) throwIfStopped(termination, kStep);
      const Pose2 a = t.body->pose(t.config(p, 0.0).data());
      const Pose2 m = t.body->pose(t.config(p, 0.5).data());
      const Pose2 b = t.body->pose(t.config(p, 1.0).data());
      t.from_state.push_back(stateAt(p, 0, interpolate(a, b, 0.0)));
      t.to_state.push_back(stateAt(p, 1, interpolate(a, b, 1.0)));
      t.motion_from.push_back(a);
      t.motion_mid.push_back(m);
      t.motion_to.push_back(b);
      const double half = 0.5 * std::hypot(b.x - a.x, b.y - a.y);
      motion_discs[ti].push_back({(a.x + b.x) / 2, (a.y + b.y) / 2,
                                  radius + (edge_check == EdgeCheck::Swept ? half : 0.0)});
    }
  }

  // Conflict tables of every unordered pair of types; the other order is the transpose.
  const unsigned threads =
      options.threads > 0 ? options.threads : std::max(1u, std::thread::hardware_concurrency());
  std::vector<PlanarOutline> outlines;
  for (const auto& t : types_) outlines.emplace_back(t->body->robotBody());
  const std::size_t nt = types_.size();
  tables_.resize(nt * nt);
  for (std::size_t ta = 0; ta < nt; ++ta) {
    for (std::size_t tb = ta; tb < nt; ++tb) {
      const Type& A = *types_[ta];
      const Type& B = *types_[tb];
      const bool same = ta == tb;
      const RigidBody& ba = A.body->robotBody();
      const RigidBody& bb = B.body->robotBody();
      const PlanarOutline& oa = outlines[ta];
      const PlanarOutline& ob = outlines[tb];
      const double reach = A.body->radius() + B.body->radius();
      auto table = std::make_unique<Table>();
      auto flipped = std::make_unique<Table>();
      std::vector<std::vector<std::uint32_t>> rows(A.num_states), cols(same ? 0 : B.num_states);
      {
        const DiscGrid grid(state_discs[ta], state_discs[tb]);
        const auto hits = parallelRows(
            A.num_states, threads, termination, [&](std::uint32_t i, std::vector<Hit>& out) {
              const Pose2& pa = A.state_pose[i];
              grid.forOverlapping(state_discs[ta][i], [&](std::uint32_t j) {
                if (same && j < i) return;  // symmetric: each unordered pair once
                const Pose2& pb = B.state_pose[j];
                if (!surelyApart(oa, pa, ob, pb) && collide(ba, pa, bb, pb)) out.emplace_back(i, j);
              });
            });
        addHits(hits, same, rows, cols);
      }
      toRows(rows, table->state_offsets, table->state_hits);
      if (!same) toRows(cols, flipped->state_offsets, flipped->state_hits);
      rows.assign(A.num_motions, {});
      cols.assign(same ? 0 : B.num_motions, {});
      {
        const DiscGrid grid(motion_discs[ta], motion_discs[tb]);
        const auto hits = parallelRows(
            A.num_motions, threads, termination, [&](std::uint32_t i, std::vector<Hit>& out) {
              grid.forOverlapping(motion_discs[ta][i], [&](std::uint32_t j) {
                if (same && j < i) return;
                if (motionsCollide(A, i, oa, B, j, ob, reach, *table)) out.emplace_back(i, j);
              });
            });
        addHits(hits, same, rows, cols);
      }
      toRows(rows, table->motion_offsets, table->motion_hits);
      if (!same) toRows(cols, flipped->motion_offsets, flipped->motion_hits);
      tables_[ta * nt + tb] = std::move(table);
      if (!same) tables_[tb * nt + ta] = std::move(flipped);
    }
  }
}

bool RoadmapConflictChecker::motionsCollide(const Type& A, std::uint32_t i, const PlanarOutline& oa,
                                            const Type& B, std::uint32_t j, const PlanarOutline& ob,
                                            double reach, const Table& states) const {
  const RigidBody& ba = A.body->robotBody();
  const RigidBody& bb = B.body->robotBody();
  if (edge_check_ == EdgeCheck::Midpoint) {
    const Pose2& ma = A.motion_mid[i];
    const Pose2& mb = B.motion_mid[j];
    return !surelyApart(oa, ma, ob, mb) && collide(ba, ma, bb, mb);
  }
  const Pose2& a0 = A.motion_from[i];
  const Pose2& a1 = A.motion_to[i];
  const Pose2& b0 = B.motion_from[j];
  const Pose2& b1 = B.motion_to[j];
  // The robots stay within `reach` of their moving centres: skip pairs whose centres never come
  // that close during the step.
  const double dx = b0.x - a0.x, dy = b0.y - a0.y;
  const double wx = (b1.x - b0.x) - (a1.x - a0.x);
  const double wy = (b1.y - b0.y) - (a1.y - a0.y);
  const double ww = wx * wx + wy * wy;
  const double s = ww > 0 ? std::clamp(-(dx * wx + dy * wy) / ww, 0.0, 1.0) : 0.0;
  const double ex = dx + s * wx, ey = dy + s * wy;
  if (ex * ex + ey * ey > reach * reach) return false;
  // sweptCollide is true when the motions collide at their start or end, which are states of
  // the table: look them up when the table holds exactly that test (the same poses; for one type
  // with itself, the pair in the order it was tested).
  auto statesCollide = [&](std::uint32_t x, std::uint32_t y) {
    if (x == kNoState || y == kNoState || (&A == &B && y < x)) return false;
    return Table::contains(states.state_offsets, states.state_hits, x, y);
  };
  if (statesCollide(A.from_state[i], B.from_state[j]) ||
      statesCollide(A.to_state[i], B.to_state[j])) {
    return true;
  }
  return sweptCollide(ba, oa, a0, a1, bb, ob, b0, b1);
}

RoadmapConflictChecker::~RoadmapConflictChecker() = default;

std::size_t RoadmapConflictChecker::tableEntries() const noexcept {
  std::size_t n = 0;
  for (const auto& t : tables_) n += t->state_hits.size() + t->motion_hits.size();
  return n;
}

const RoadmapConflictChecker::Table& RoadmapConflictChecker::table(AgentId a, AgentId b) const {
  return *tables_[std::size_t(type_of_[a]) * types_.size() + type_of_[b]];
}

bool RoadmapConflictChecker::statesHit(AgentId a, const Place& x, AgentId b, const Place& y) const {
  const Table& t = table(a, b);
  return Table::contains(t.state_offsets, t.state_hits, types_[type_of_[a]]->stateIndex(x),
                         types_[type_of_[b]]->stateIndex(y));
}

bool RoadmapConflictChecker::motionsHit(AgentId a, const Place& x, AgentId b,
                                        const Place& y) const {
  const Table& t = table(a, b);
  return Table::contains(t.motion_offsets, t.motion_hits, types_[type_of_[a]]->motionIndex(x),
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
  const Table& t = table(self, other);
  const std::uint32_t row = types_[type_of_[self]]->stateIndex(place);
  const Type& o = *types_[type_of_[other]];
  for (std::uint32_t i = t.state_offsets[row]; i < t.state_offsets[row + 1]; ++i) {
    out.push_back(o.state_place[t.state_hits[i]]);
  }
}

void RoadmapConflictChecker::conflictingMotions(AgentId self, const Place& motion, AgentId other,
                                                std::vector<Place>& out) const {
  const Table& t = table(self, other);
  const std::uint32_t row = types_[type_of_[self]]->motionIndex(motion);
  const Type& o = *types_[type_of_[other]];
  for (std::uint32_t i = t.motion_offsets[row]; i < t.motion_offsets[row + 1]; ++i) {
    out.push_back(o.motion_place[t.motion_hits[i]]);
  }
}

}  // namespace mrmp
