#include "mrmp/envs/lattice_conflict_checker.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "mrmp/geometry/swept.hpp"
#include "mrmp/error.hpp"

namespace mrmp {
namespace {

constexpr int kWaitDir = 4;  // direction code of a wait: (dx + 1) * 3 + (dy + 1) with dx = dy = 0
constexpr int kNumDirs = 9;

int dirCode(int dx, int dy) { return (dx + 1) * 3 + (dy + 1); }
int dirX(int dir) { return dir / 3 - 1; }
int dirY(int dir) { return dir % 3 - 1; }

}  // namespace

// Stencils of one ordered pair of robot types.
struct LatticeConflictChecker::Stencils {
  int rv = 0;                        // vertex offsets (lattice units) within [-rv, rv]
  std::vector<std::uint8_t> vertex;  // (2 rv + 1)^2
  std::vector<std::pair<int, int>> vertex_list;
  int rm = 0;  // motion offsets (half units) within [-rm, rm]
  bool swept = false;
  std::vector<std::uint8_t> motion;  // midpoint: (2 rm + 1)^2; swept: 81 of them
  // Per move direction of the first agent: the moves of the second that collide with it, as
  // offsets of their start from the first move's start and their direction.
  struct Move {
    int ox, oy, dir;
  };
  std::vector<Move> motion_list[kNumDirs];

  int vertexIndex(int dx, int dy) const { return (dy + rv) * (2 * rv + 1) + (dx + rv); }
  bool vertexHit(int dx, int dy) const {
    if (dx < -rv || dx > rv || dy < -rv || dy > rv) return false;
    return vertex[vertexIndex(dx, dy)] != 0;
  }
  std::size_t motionIndex(int da, int db, int dx, int dy) const {
    const std::size_t side = 2 * rm + 1;
    const std::size_t cell = std::size_t(dy + rm) * side + (dx + rm);
    return swept ? (std::size_t(da) * kNumDirs + db) * side * side + cell : cell;
  }
  bool motionHit(int da, int db, int dx, int dy) const {
    if (dx < -rm || dx > rm || dy < -rm || dy > rm) return false;
    return motion[motionIndex(da, db, dx, dy)] != 0;
  }
  // Fills motion_list[da]. A move from lattice point (0, 0) in direction da has its midpoint at
  // (dirX(da), dirY(da)) half units; every move of the second agent whose midpoint lies within
  // the stencil is tested.
  void listMoves(int da, const std::vector<bool>& used) {
    const int hx0 = dirX(da), hy0 = dirY(da);
    for (int dy = -rm; dy <= rm; ++dy) {
      for (int dx = -rm; dx <= rm; ++dx) {
        const int hx = hx0 + dx, hy = hy0 + dy;
        // Moves through midpoint (hx, hy) half units: from floor(h / 2) or the point beyond.
        const int lx = hx >> 1, ly = hy >> 1;
        const bool odd_x = (hx & 1) != 0, odd_y = (hy & 1) != 0;
        for (int sx = 0; sx <= int(odd_x); ++sx) {
          for (int sy = 0; sy <= int(odd_y); ++sy) {
            // Start (lx + sx, ly + sy), end mirrored through the midpoint.
            const int mx = odd_x ? 1 - 2 * sx : 0, my = odd_y ? 1 - 2 * sy : 0;
            const int db = dirCode(mx, my);
            if (used[db] && motionHit(da, db, dx, dy)) {
              motion_list[da].push_back(Move{lx + sx, ly + sy, db});
            }
          }
        }
      }
    }
  }
};

LatticeConflictChecker::LatticeConflictChecker(const Instance& instance,
                                               std::vector<std::shared_ptr<const RobotBody>> bodies,
                                               EdgeCheck edge_check, const Termination* termination)
    : edge_check_(edge_check) {
  if (instance.size() == 0) throw InputError("lattice conflict checker: no agents");
  if (bodies.size() != instance.size()) {
    throw InputError("lattice conflict checker: one robot body per agent expected");
  }
  roadmap_ = instance.agents[0].roadmap.get();
  for (const Agent& a : instance.agents) {
    if (a.roadmap.get() != roadmap_) {
      throw InputError("lattice conflict checker: all agents must share one lattice roadmap");
    }
  }
  if (!roadmap_->lattice()) throw InputError("lattice conflict checker: roadmap is not a lattice");
  if (!roadmap_->unitDurations()) {
    throw InputError("lattice conflict checker: edges must last one timestep");
  }
  // Which move directions occur, so swept stencils are computed only for those.
  std::vector<bool> used(kNumDirs, false);
  used[kWaitDir] = true;
  constexpr const char* kStep = "lattice conflict checker";
  for (EdgeId e = 0; e < roadmap_->numEdges(); ++e) {
    if ((e & 0xffff) == 0) throwIfStopped(termination, kStep);
    const int dx =
        roadmap_->latticeX(roadmap_->target(e)) - roadmap_->latticeX(roadmap_->source(e));
    const int dy =
        roadmap_->latticeY(roadmap_->target(e)) - roadmap_->latticeY(roadmap_->source(e));
    if (std::abs(dx) > 1 || std::abs(dy) > 1) {
      throw InputError("lattice conflict checker: edges must join neighbouring lattice points");
    }
    used[dirCode(dx, dy)] = true;
  }

  // Robot types by body identity.
  std::vector<const RobotBody*> types;
  type_of_.resize(instance.size());
  for (AgentId a = 0; a < instance.size(); ++a) {
    if (!bodies[a])
      throw InputError("lattice conflict checker: " + instance.describe(a) + " has no body");
    const auto it = std::find(types.begin(), types.end(), bodies[a].get());
    type_of_[a] = int(it - types.begin());
    if (it == types.end()) types.push_back(bodies[a].get());
  }
  num_types_ = int(types.size());

  const double s = roadmap_->lattice()->spacing;
  pairs_.resize(std::size_t(num_types_) * num_types_);
  for (int ta = 0; ta < num_types_; ++ta) {
    for (int tb = 0; tb < num_types_; ++tb) {
      const RigidBody& A = types[ta]->robotBody();
      const RigidBody& B = types[tb]->robotBody();
      auto st = std::make_unique<Stencils>();
      const double reach = types[ta]->radius() + types[tb]->radius();
      st->rv = int(std::floor(reach / s)) + 1;
      st->vertex.assign(std::size_t(2 * st->rv + 1) * (2 * st->rv + 1), 0);
      for (int dy = -st->rv; dy <= st->rv; ++dy) {
        for (int dx = -st->rv; dx <= st->rv; ++dx) {
          if (collide(A, Pose2{0, 0, 0}, B, Pose2{dx * s, dy * s, 0})) {
            st->vertex[st->vertexIndex(dx, dy)] = 1;
            st->vertex_list.emplace_back(dx, dy);
          }
        }
      }
      st->swept = edge_check == EdgeCheck::Swept;
      const double motion_reach = reach + (st->swept ? 2.0 * s * std::sqrt(2.0) : 0.0);
      st->rm = int(std::floor(2.0 * motion_reach / s)) + 1;
      const std::size_t side = 2 * st->rm + 1;
      st->motion.assign(side * side * (st->swept ? kNumDirs * kNumDirs : 1), 0);
      for (int dy = -st->rm; dy <= st->rm; ++dy) {
        for (int dx = -st->rm; dx <= st->rm; ++dx) {
          // A swept offset takes up to 81 continuous tests: check at every offset.
          throwIfStopped(termination, kStep);
          const double ox = dx * s / 2, oy = dy * s / 2;  // B's midpoint relative to A's
          if (!st->swept) {
            st->motion[st->motionIndex(0, 0, dx, dy)] =
                collide(A, Pose2{0, 0, 0}, B, Pose2{ox, oy, 0}) ? 1 : 0;
            continue;
          }
          for (int da = 0; da < kNumDirs; ++da) {
            if (!used[da]) continue;
            for (int db = 0; db < kNumDirs; ++db) {
              if (!used[db]) continue;
              // A moves through its midpoint (0, 0), B through (ox, oy), over one timestep.
              const Pose2 a0{-dirX(da) * s / 2, -dirY(da) * s / 2, 0};
              const Pose2 a1{dirX(da) * s / 2, dirY(da) * s / 2, 0};
              const Pose2 b0{ox - dirX(db) * s / 2, oy - dirY(db) * s / 2, 0};
              const Pose2 b1{ox + dirX(db) * s / 2, oy + dirY(db) * s / 2, 0};
              st->motion[st->motionIndex(da, db, dx, dy)] =
                  sweptCollide(A, a0, a1, B, b0, b1) ? 1 : 0;
            }
          }
        }
      }
      for (int da = 0; da < kNumDirs; ++da) {
        if (used[da]) st->listMoves(da, used);
      }
      pairs_[std::size_t(ta) * num_types_ + tb] = std::move(st);
    }
  }
}

LatticeConflictChecker::~LatticeConflictChecker() = default;

const LatticeConflictChecker::Stencils& LatticeConflictChecker::stencils(AgentId a,
                                                                         AgentId b) const {
  return *pairs_[std::size_t(type_of_[a]) * num_types_ + type_of_[b]];
}

int LatticeConflictChecker::vertexStencilSize(AgentId a, AgentId b) const {
  return int(stencils(a, b).vertex_list.size());
}

LatticeConflictChecker::Occupancy LatticeConflictChecker::stateOf(const Path& p,
                                                                  Timestep t) const noexcept {
  const VertexId v = p[std::min<std::size_t>(t, p.size() - 1)].vertex;
  return Occupancy{2 * roadmap_->latticeX(v), 2 * roadmap_->latticeY(v), kWaitDir};
}

LatticeConflictChecker::Occupancy LatticeConflictChecker::motionOf(const Path& p,
                                                                   Timestep t) const noexcept {
  const std::size_t i = std::min<std::size_t>(t, p.size() - 1);
  const VertexId u = p[i].vertex;
  const VertexId v = p[std::min(i + 1, p.size() - 1)].vertex;
  const int ux = roadmap_->latticeX(u), uy = roadmap_->latticeY(u);
  const int vx = roadmap_->latticeX(v), vy = roadmap_->latticeY(v);
  return Occupancy{ux + vx, uy + vy, dirCode(vx - ux, vy - uy)};
}

bool LatticeConflictChecker::statesConflict(AgentId a, const Occupancy& x, AgentId b,
                                            const Occupancy& y) const noexcept {
  return stencils(a, b).vertexHit((y.hx - x.hx) / 2, (y.hy - x.hy) / 2);
}

bool LatticeConflictChecker::motionsConflict(AgentId a, const Occupancy& x, AgentId b,
                                             const Occupancy& y) const noexcept {
  return stencils(a, b).motionHit(x.dir, y.dir, y.hx - x.hx, y.hy - x.hy);
}

namespace {

void checkUnitPath(const Path& p) {
  if (p.empty() || p.front().time != 0 || p.back().time != Timestep(p.size() - 1)) {
    throw std::invalid_argument("lattice conflict checker: paths need one step per timestep");
  }
}

}  // namespace

std::optional<Conflict> LatticeConflictChecker::firstConflict(const Solution& solution) const {
  const auto n = static_cast<AgentId>(solution.size());
  Timestep horizon = 0;
  for (const Path& p : solution) {
    checkUnitPath(p);
    horizon = std::max(horizon, endTime(p));
  }
  // Candidate pairs come from a sweep over x; the stencil decides.
  int reach_v = 0, reach_m = 0;
  for (const auto& st : pairs_) {
    reach_v = std::max(reach_v, 2 * st->rv);
    reach_m = std::max(reach_m, st->rm);
  }
  std::vector<Occupancy> occ(n);
  std::vector<AgentId> order(n);
  std::iota(order.begin(), order.end(), 0);
  auto scan = [&](int reach, bool motion, AgentId& best_a, AgentId& best_b) {
    std::sort(order.begin(), order.end(),
              [&](AgentId p, AgentId q) { return occ[p].hx < occ[q].hx; });
    best_a = n;
    best_b = n;
    for (AgentId i = 0; i < n; ++i) {
      const AgentId p = order[i];
      for (AgentId j = i + 1; j < n && occ[order[j]].hx - occ[p].hx <= reach; ++j) {
        const AgentId q = order[j];
        if (std::abs(occ[q].hy - occ[p].hy) > reach) continue;
        const AgentId a = std::min(p, q), b = std::max(p, q);
        if (best_a < n && std::make_pair(a, b) >= std::make_pair(best_a, best_b)) continue;
        const bool hit =
            motion ? motionsConflict(a, occ[a], b, occ[b]) : statesConflict(a, occ[a], b, occ[b]);
        if (hit) {
          best_a = a;
          best_b = b;
        }
      }
    }
    return best_a < n;
  };
  auto motion_place = [&](const Path& p, Timestep t) {
    const std::size_t i = std::min<std::size_t>(t, p.size() - 1);
    const VertexId u = p[i].vertex;
    const VertexId v = p[std::min(i + 1, p.size() - 1)].vertex;
    return u == v ? vertexPlace(u) : Place{u, roadmap_->findEdge(u, v), 0};
  };
  for (Timestep t = 0; t <= horizon; ++t) {
    AgentId a, b;
    for (AgentId i = 0; i < n; ++i) occ[i] = stateOf(solution[i], t);
    if (scan(reach_v, false, a, b)) {
      const Place pa =
          vertexPlace(solution[a][std::min<std::size_t>(t, solution[a].size() - 1)].vertex);
      const Place pb =
          vertexPlace(solution[b][std::min<std::size_t>(t, solution[b].size() - 1)].vertex);
      return Conflict{ConflictKind::Vertex, t, a, b, pa, pb};
    }
    if (t == horizon) break;
    for (AgentId i = 0; i < n; ++i) occ[i] = motionOf(solution[i], t);
    if (scan(reach_m, true, a, b)) {
      return Conflict{ConflictKind::Motion,        t, a, b, motion_place(solution[a], t),
                      motion_place(solution[b], t)};
    }
  }
  return std::nullopt;
}

std::optional<Conflict> LatticeConflictChecker::pairConflict(AgentId lo, const Path& plo,
                                                             AgentId hi, const Path& phi) const {
  const Stencils& st = stencils(lo, hi);
  const int reach = std::max(2 * st.rv, st.rm);  // half units beyond which nothing conflicts
  const Timestep horizon = std::max(endTime(plo), endTime(phi));
  auto place = [&](const Path& p, Timestep t) {
    const std::size_t i = std::min<std::size_t>(t, p.size() - 1);
    const VertexId u = p[i].vertex;
    const VertexId v = p[std::min(i + 1, p.size() - 1)].vertex;
    return u == v ? vertexPlace(u) : Place{u, roadmap_->findEdge(u, v), 0};
  };
  for (Timestep t = 0; t <= horizon;) {
    const Occupancy x = stateOf(plo, t), y = stateOf(phi, t);
    if (statesConflict(lo, x, hi, y)) {
      return Conflict{ConflictKind::Vertex,
                      t,
                      lo,
                      hi,
                      vertexPlace(plo[std::min<std::size_t>(t, plo.size() - 1)].vertex),
                      vertexPlace(phi[std::min<std::size_t>(t, phi.size() - 1)].vertex)};
    }
    if (t == horizon) break;
    if (motionsConflict(lo, motionOf(plo, t), hi, motionOf(phi, t))) {
      return Conflict{ConflictKind::Motion, t, lo, hi, place(plo, t), place(phi, t)};
    }
    // Each agent moves at most 2 half units per axis and timestep, so the gap closes by at most
    // 4 per timestep (and a motion's midpoint lies within 2 of its start): skip the timesteps
    // at which the two cannot have come within reach.
    const int gap = std::max(std::abs(x.hx - y.hx), std::abs(x.hy - y.hy));
    t += std::max(1, (gap - reach - 1) / 4);
  }
  return std::nullopt;
}

void LatticeConflictChecker::conflictsWith(const Solution& solution, AgentId a, const Path& path_a,
                                           std::vector<Conflict>& out) const {
  checkUnitPath(path_a);
  for (AgentId b = 0; b < solution.size(); ++b) {
    if (b == a) continue;
    checkUnitPath(solution[b]);
    const auto c =
        a < b ? pairConflict(a, path_a, b, solution[b]) : pairConflict(b, solution[b], a, path_a);
    if (c) out.push_back(*c);
  }
}

bool LatticeConflictChecker::pathsConflict(AgentId a, const Path& pa, AgentId b,
                                           const Path& pb) const {
  checkUnitPath(pa);
  checkUnitPath(pb);
  return a < b ? pairConflict(a, pa, b, pb).has_value() : pairConflict(b, pb, a, pa).has_value();
}

void LatticeConflictChecker::conflictingStates(AgentId self, const Place& place, AgentId other,
                                               std::vector<Place>& out) const {
  const Stencils& st = stencils(self, other);
  const int ix = roadmap_->latticeX(place.vertex), iy = roadmap_->latticeY(place.vertex);
  for (const auto& [dx, dy] : st.vertex_list) {
    const VertexId v = roadmap_->latticeVertex(ix + dx, iy + dy);
    if (v != kNoVertex) out.push_back(vertexPlace(v));
  }
}

void LatticeConflictChecker::conflictingMotions(AgentId self, const Place& motion, AgentId other,
                                                std::vector<Place>& out) const {
  const Stencils& st = stencils(self, other);
  VertexId u0 = motion.vertex;
  int da = kWaitDir;
  if (!motion.atVertex()) {
    u0 = roadmap_->source(motion.edge);
    const VertexId v = roadmap_->target(motion.edge);
    da = dirCode(roadmap_->latticeX(v) - roadmap_->latticeX(u0),
                 roadmap_->latticeY(v) - roadmap_->latticeY(u0));
  }
  const int ux = roadmap_->latticeX(u0), uy = roadmap_->latticeY(u0);
  for (const Stencils::Move& m : st.motion_list[da]) {
    const VertexId u = roadmap_->latticeVertex(ux + m.ox, uy + m.oy);
    if (u == kNoVertex) continue;
    if (m.dir == kWaitDir) {
      out.push_back(vertexPlace(u));
      continue;
    }
    const VertexId v = roadmap_->latticeVertex(ux + m.ox + dirX(m.dir), uy + m.oy + dirY(m.dir));
    if (v == kNoVertex) continue;
    const EdgeId e = roadmap_->findEdge(u, v);
    if (e != kNoEdge) out.push_back(Place{u, e, 0});
  }
}

}  // namespace mrmp
