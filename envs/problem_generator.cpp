#include "mrmp/envs/problem_generator.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <numeric>
#include <random>
#include <sstream>
#include <unordered_map>

#include "mrmp/envs/movingai.hpp"
#include "mrmp/envs/robot_body.hpp"
#include "mrmp/envs/workspace.hpp"
#include "mrmp/geometry/swept.hpp"
#include "mrmp/error.hpp"
#include "mrmp/robots/urdf_robot.hpp"

namespace mrmp {
namespace {

namespace fs = std::filesystem;

constexpr double kTwoPi = 6.28318530717958647692;
constexpr std::size_t kMaxGridStates = std::size_t(1) << 17;  // auto coarse grids stay below
constexpr std::size_t kMaxLatticePoints = std::size_t(1) << 22;
constexpr int kSe2Yaws = 4;              // yaws of the coarse grid for SE(2) robots
constexpr int kGoalTriesPerStart = 100;  // then the start is given up for a new one
constexpr int kBisections = 4;  // halvings of a grid motion that clearances do not prove free
constexpr double kClearanceAccuracy = 1e-8;  // ObstacleSet::distance is accurate to about 1e-9

// Uniform in [0, 1) from the generator's raw output: identical on every standard library.
double unit(std::mt19937_64& rng) { return double(rng() >> 11) * 0x1.0p-53; }

double round3(double v) { return std::round(v * 1000.0) / 1000.0; }

// Shortest text that reads back as the same double.
std::string number(double v) {
  if (v == 0.0) v = 0.0;  // no "-0"
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string numbers(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + number(v[i]);
  return s + "]";
}

// A double-quoted YAML scalar.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    if (static_cast<unsigned char>(ch) < 0x20) {
      throw InputError("generate problem: a name or path has a control character: " + s);
    }
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out + "\"";
}

// `file` as the problem loader will find it from a file in `dir`.
std::string relativeTo(const std::string& file, const fs::path& dir) {
  const fs::path target = fs::weakly_canonical(fs::absolute(file));
  const fs::path base = fs::weakly_canonical(fs::absolute(dir.empty() ? fs::path(".") : dir));
  const fs::path rel = target.lexically_relative(base);
  return rel.empty() ? target.generic_string() : rel.generic_string();
}

// A regular grid over a robot type's configuration space: point (ix, iy) at
// (ox + ix * h, oy + iy * h), yaws iyaw * 2 pi / nyaw.
struct GridShape {
  double ox = 0, oy = 0, h = 1;
  int nx = 1, ny = 1, nyaw = 1;
  std::size_t states() const { return std::size_t(nx) * std::size_t(ny) * std::size_t(nyaw); }
};

// Connected components of the collision-free states of a GridShape, joined by collision-free
// straight motions to the 4 neighbours at the same yaw and to the next yaw in place. `exact`
// (lattices) decides motions as the lattice roadmap builder does: midpoint valid and the swept
// check; otherwise a motion is free when clearances prove it (see clearMotion): conservative,
// a motion that grazes an obstacle counts as blocked.
class FreeGrid {
 public:
  FreeGrid(const Workspace& ws, const RobotBody& body, const GridShape& shape, bool exact)
      : ws_(ws), body_(body), s_(shape), exact_(exact) {
    const std::size_t n = s_.states();
    comp_.assign(n, -1);
    clearance_.assign(n, 0.0);
    std::vector<int> parent(n);
    std::iota(parent.begin(), parent.end(), 0);
    // The longest sweep of a grid motion (a step along x or y, a turn to the next yaw).
    const RigidBody& rb = body_.obstacleBody();
    const Pose2 o{};
    const double step =
        std::max({sweepLength(rb, o, Pose2{s_.h, 0, 0}), sweepLength(rb, o, Pose2{0, s_.h, 0}),
                  sweepLength(rb, o, Pose2{0, 0, kTwoPi / s_.nyaw})});
    for (std::size_t i = 0; i < n; ++i) {
      const Pose2 p = pose(i);
      if (exact_) {
        if (valid(p)) comp_[i] = int(i);
        continue;
      }
      // Clearance falls by at most the sweep length of a motion, so a state next to a well
      // clear one needs no query: its clearance is at least the neighbour's minus that sweep.
      // Past one grid step it still certifies every motion from the state.
      double bound = 0;
      const std::size_t previous[3] = {i % s_.nyaw > 0 ? i - 1 : n,
                                       (i / s_.nyaw) % s_.nx > 0 ? i - s_.nyaw : n,
                                       i / s_.nyaw >= std::size_t(s_.nx) ? i - s_.nyaw * s_.nx : n};
      for (const std::size_t j : previous) {
        if (j < n && clearance_[j] > step) {
          bound = std::max(bound, clearance_[j] - sweepLength(rb, pose(j), p));
        }
      }
      // Otherwise one distance query: a positive distance (beyond its accuracy) is a free state.
      clearance_[i] = bound > step ? bound : ws_.obstacles->distance(rb, p);
      if (clearance_[i] > kClearanceAccuracy) comp_[i] = int(i);
    }
    auto find = [&](int a) {
      while (parent[a] != a) a = parent[a] = parent[parent[a]];
      return a;
    };
    for (std::size_t i = 0; i < n; ++i) {
      if (comp_[i] < 0) continue;
      const int iyaw = int(i % s_.nyaw);
      const int ix = int(i / s_.nyaw) % s_.nx;
      const int iy = int(i / s_.nyaw) / s_.nx;
      std::size_t next[3];
      int count = 0;
      if (ix + 1 < s_.nx) next[count++] = i + s_.nyaw;
      if (iy + 1 < s_.ny) next[count++] = i + std::size_t(s_.nyaw) * s_.nx;
      if (s_.nyaw > 2 || (s_.nyaw == 2 && iyaw == 0))
        next[count++] = i - iyaw + (iyaw + 1) % s_.nyaw;
      for (int k = 0; k < count; ++k) {
        const std::size_t j = next[k];
        if (comp_[j] < 0 || find(int(i)) == find(int(j))) continue;
        if (motionFree(pose(i), clearance_[i], pose(j), clearance_[j])) {
          parent[find(int(i))] = find(int(j));
        }
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (comp_[i] >= 0) comp_[i] = find(int(i));
    }
  }

  // The components configuration c reaches by a free straight motion to a neighbouring grid
  // state (lattices: the component of c's own lattice point). Sorted.
  std::vector<int> components(const double* c) const {
    const Pose2 p = body_.pose(c);
    const double fx = (p.x - s_.ox) / s_.h;
    const double fy = (p.y - s_.oy) / s_.h;
    std::vector<int> out;
    if (exact_) {
      const long ix = std::lround(fx), iy = std::lround(fy);
      if (std::abs(fx - double(ix)) < 1e-6 && std::abs(fy - double(iy)) < 1e-6 && ix >= 0 &&
          iy >= 0 && ix < s_.nx && iy < s_.ny && comp_[index(int(ix), int(iy), 0)] >= 0) {
        out.push_back(comp_[index(int(ix), int(iy), 0)]);
      }
      return out;
    }
    const double here = ws_.obstacles->distance(body_.obstacleBody(), p);
    const int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
    for (int iy = std::max(0, y0); iy <= std::min(s_.ny - 1, y0 + 1); ++iy) {
      for (int ix = std::max(0, x0); ix <= std::min(s_.nx - 1, x0 + 1); ++ix) {
        for (int iyaw = 0; iyaw < s_.nyaw; ++iyaw) {
          const std::size_t i = index(ix, iy, iyaw);
          if (comp_[i] < 0 || std::find(out.begin(), out.end(), comp_[i]) != out.end()) continue;
          if (motionFree(p, here, pose(i), clearance_[i])) out.push_back(comp_[i]);
        }
      }
    }
    std::sort(out.begin(), out.end());
    return out;
  }

 private:
  std::size_t index(int ix, int iy, int iyaw) const {
    return (std::size_t(iy) * s_.nx + std::size_t(ix)) * s_.nyaw + std::size_t(iyaw);
  }
  Pose2 pose(std::size_t i) const {
    const int iyaw = int(i % s_.nyaw);
    const std::size_t cell = i / s_.nyaw;
    const double yaw = body_.space() == ConfigSpace::SE2 ? iyaw * kTwoPi / s_.nyaw : 0.0;
    return Pose2{s_.ox + double(cell % s_.nx) * s_.h, s_.oy + double(cell / s_.nx) * s_.h, yaw};
  }
  // The problem loader's state test: in the bounds and clear of every obstacle.
  bool valid(const Pose2& p) const {
    if (p.x < ws_.min_x || p.x > ws_.max_x || p.y < ws_.min_y || p.y > ws_.max_y) return false;
    return !ws_.obstacles->collides(body_.obstacleBody(), p);
  }
  bool motionFree(const Pose2& a, double da, const Pose2& b, double db) const {
    if (exact_) {
      return valid(interpolate(a, b, 0.5)) &&
             !sweptCollide(*ws_.obstacles, body_.obstacleBody(), a, b);
    }
    return clearMotion(a, da, b, db, kBisections);
  }
  // No point of the body moves farther than the sweep length: when the clearances at the two
  // ends add up to more, every intermediate pose is clear of the one end or the other. Else
  // the halves are tried, a few times; what is still not proven counts as blocked.
  bool clearMotion(const Pose2& a, double da, const Pose2& b, double db, int depth) const {
    const RigidBody& rb = body_.obstacleBody();
    if (da + db > sweepLength(rb, a, b)) return true;
    if (depth == 0) return false;
    const Pose2 m = interpolate(a, b, 0.5);
    const double dm = ws_.obstacles->distance(rb, m);
    return dm > kClearanceAccuracy && clearMotion(a, da, m, dm, depth - 1) &&
           clearMotion(m, dm, b, db, depth - 1);
  }

  const Workspace& ws_;
  const RobotBody& body_;
  GridShape s_;
  bool exact_;
  std::vector<int> comp_;  // component (a state index) of each free state, -1 when in collision
  std::vector<double> clearance_;
};

struct RobotType {
  std::string urdf;  // as given
  std::string stem;
  std::shared_ptr<const RobotBody> body;
  std::unique_ptr<FreeGrid> grid;
};

// Placed configurations, hashed on a uniform grid of cells no smaller than two robots' reach.
class PlacedSet {
 public:
  explicit PlacedSet(double cell) : cell_(cell) {}
  bool clashes(const RobotBody& body, const std::vector<double>& c) const {
    const long cx = cellOf(c[0]), cy = cellOf(c[1]);
    for (long y = cy - 1; y <= cy + 1; ++y) {
      for (long x = cx - 1; x <= cx + 1; ++x) {
        const auto it = cells_.find(key(x, y));
        if (it == cells_.end()) continue;
        for (const std::size_t i : it->second) {
          const auto& [other, oc] = placed_[i];
          if (std::hypot(c[0] - oc[0], c[1] - oc[1]) > body.radius() + other->radius()) continue;
          if (collide(body.robotBody(), body.pose(c.data()), other->robotBody(),
                      other->pose(oc.data()))) {
            return true;
          }
        }
      }
    }
    return false;
  }
  void add(const RobotBody* body, const std::vector<double>& c) {
    cells_[key(cellOf(c[0]), cellOf(c[1]))].push_back(placed_.size());
    placed_.emplace_back(body, c);
  }

 private:
  long cellOf(double v) const { return long(std::floor(v / cell_)); }
  static std::uint64_t key(long x, long y) {
    return (static_cast<std::uint64_t>(x) << 32) ^ (static_cast<std::uint64_t>(y) & 0xffffffffu);
  }
  double cell_;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells_;
  std::vector<std::pair<const RobotBody*, std::vector<double>>> placed_;
};

void checkParams(const ProblemGenParams& p, bool lattice, bool rotation) {
  if (p.robots.empty()) throw InputError("generate problem: no robot types given");
  if (p.count < 1) throw InputError("generate problem: the team needs at least 1 robot");
  if (p.roadmap != "prm" && p.roadmap != "prmstar" && !lattice) {
    throw InputError("generate problem: roadmap must be prm, prmstar or lattice, got '" +
                     p.roadmap + "'");
  }
  if (lattice && rotation) {
    throw InputError("generate problem: lattice roadmaps are R(2): rotation must be off");
  }
  if (p.vertices < 1 || p.k < 1) {
    throw InputError("generate problem: roadmap vertices and k must be at least 1");
  }
  if (!(p.spacing > 0) || !std::isfinite(p.spacing)) {
    throw InputError("generate problem: lattice spacing must be a positive number");
  }
  if (!(p.coarse_step >= 0) || !std::isfinite(p.coarse_step)) {
    throw InputError("generate problem: coarse step must be 0 (automatic) or positive");
  }
  if (p.max_attempts < 1) throw InputError("generate problem: max_attempts must be at least 1");
}

// The coarse grid of a prm/prmstar problem (see ProblemGenParams::coarse_step).
GridShape coarseGrid(const Workspace& ws, bool map, double step, int nyaw) {
  GridShape g;
  g.nyaw = nyaw;
  const double extent = std::max(ws.max_x - ws.min_x, ws.max_y - ws.min_y);
  g.h = step > 0 ? step : map ? 0.5 : extent / 64;
  for (;;) {
    // On maps the points start at the first cell's centre, so doubling keeps cell centres.
    g.ox = ws.min_x + (map ? 0.5 : g.h / 2);
    g.oy = ws.min_y + (map ? 0.5 : g.h / 2);
    const double nx = std::max(1.0, std::floor((ws.max_x - g.ox) / g.h) + 1);
    const double ny = std::max(1.0, std::floor((ws.max_y - g.oy) / g.h) + 1);
    if (nx * ny * nyaw <= double(kMaxGridStates)) {
      g.nx = int(nx);
      g.ny = int(ny);
      return g;
    }
    if (step > 0) {
      throw InputError("generate problem: coarse step " + number(step) + " gives a grid of " +
                       number(nx * ny * nyaw) + " states, over " + std::to_string(kMaxGridStates));
    }
    g.h *= 2;
  }
}

}  // namespace

GeneratedProblem generateProblem(const ProblemGenParams& params, const std::string& out_file) {
  const bool lattice = params.roadmap == "lattice";
  const bool rotation = params.rotation.value_or(!lattice);
  checkParams(params, lattice, rotation);
  const ConfigSpace space = rotation ? ConfigSpace::SE2 : ConfigSpace::R2;
  // A lattice start or goal must be a lattice vertex (a point with an edge): always checked.
  const bool connected = params.connected || lattice;

  // The workspace, as the problem loader builds it.
  std::string ext = fs::path(params.workspace).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char ch) { return std::tolower(ch); });
  const bool map = ext == ".map";
  Workspace ws;
  if (map) {
    if (params.bounds) {
      throw InputError("generate problem: bounds come from the map " + params.workspace +
                       "; bounds are for mesh workspaces");
    }
    ws = gridWorkspace(loadMovingAiMap(params.workspace));
  } else {
    if (!params.bounds) {
      throw InputError("generate problem: the mesh workspace " + params.workspace +
                       " needs bounds min_x,min_y,max_x,max_y (the free floor)");
    }
    if (!fs::exists(params.workspace)) throw ParseError(params.workspace, 0, "no such file");
    ws = meshWorkspace({MeshObstacle{params.workspace}}, *params.bounds);
  }

  // Robot types; the loader makes one type (and one roadmap) per URDF file.
  std::vector<RobotType> types(params.robots.size());
  std::map<std::string, int> members;
  for (std::size_t t = 0; t < types.size(); ++t) {
    types[t].urdf = params.robots[t];
    types[t].stem = fs::path(params.robots[t]).stem().string();
    RobotModel model = loadUrdf(params.robots[t]);
    types[t].body = std::make_shared<const RobotBody>(model.name, std::move(model.shapes), space);
  }
  for (int i = 0; i < params.count; ++i) {
    ++members[fs::weakly_canonical(params.robots[std::size_t(i) % types.size()]).string()];
  }
  if (!lattice) {
    for (const auto& [urdf, n] : members) {
      if (params.vertices < std::size_t(2 * n)) {
        throw InputError("generate problem: " + std::to_string(params.vertices) +
                         " roadmap vertices cannot hold the " + std::to_string(2 * n) +
                         " starts and goals of robot type " + fs::path(urdf).stem().string());
      }
    }
  }

  // The lattice (as the loader lays it out from the written origin and spacing).
  GridShape lat;
  if (lattice) {
    lat.h = params.spacing;
    lat.ox = ws.min_x + (map ? 0.5 : params.spacing / 2);
    lat.oy = ws.min_y + (map ? 0.5 : params.spacing / 2);
    const double nx = std::floor((ws.max_x - lat.ox) / lat.h + 1e-9) + 1;
    const double ny = std::floor((ws.max_y - lat.oy) / lat.h + 1e-9) + 1;
    if (!(nx >= 1 && ny >= 1 && nx * ny <= double(kMaxLatticePoints))) {
      throw InputError("generate problem: lattice spacing " + number(params.spacing) +
                       " gives no lattice points or more than " +
                       std::to_string(kMaxLatticePoints));
    }
    lat.nx = int(nx);
    lat.ny = int(ny);
  }
  auto gridOf = [&](RobotType& type) -> const FreeGrid& {
    if (!type.grid) {
      const GridShape shape =
          lattice ? lat : coarseGrid(ws, map, params.coarse_step, rotation ? kSe2Yaws : 1);
      type.grid = std::make_unique<FreeGrid>(ws, *type.body, shape, lattice);
    }
    return *type.grid;
  };

  std::mt19937_64 rng(params.seed);
  auto sample = [&]() {
    std::vector<double> c;
    if (lattice) {
      const auto ix = rng() % std::uint64_t(lat.nx);
      const auto iy = rng() % std::uint64_t(lat.ny);
      c = {lat.ox + double(ix) * lat.h, lat.oy + double(iy) * lat.h};
    } else {
      c = {round3(ws.min_x + unit(rng) * (ws.max_x - ws.min_x)),
           round3(ws.min_y + unit(rng) * (ws.max_y - ws.min_y))};
      if (rotation) c.push_back(double(std::int64_t(rng() % 6283) - 3141) / 1000.0);
    }
    return c;
  };
  auto isFree = [&](const RobotBody& body, const std::vector<double>& c) {
    if (c[0] < ws.min_x || c[0] > ws.max_x || c[1] < ws.min_y || c[1] > ws.max_y) return false;
    return !ws.obstacles->collides(body.obstacleBody(), body.pose(c.data()));
  };

  double reach = 0;
  for (const RobotType& t : types) reach = std::max(reach, 2 * t.body->radius());
  PlacedSet starts(reach), goals(reach);
  GeneratedProblem out;
  out.rotation = rotation;
  for (int i = 0; i < params.count; ++i) {
    RobotType& type = types[std::size_t(i) % types.size()];
    const RobotBody& body = *type.body;
    GeneratedRobot robot{type.stem + "-" + std::to_string(i), type.urdf, {}, {}};
    bool placed = false;
    for (int used = 0; used < params.max_attempts && !placed;) {
      robot.start = sample();
      ++used;
      if (!isFree(body, robot.start) || starts.clashes(body, robot.start)) continue;
      std::vector<int> reached;
      if (connected) {
        reached = gridOf(type).components(robot.start.data());
        if (reached.empty()) continue;
      }
      for (int g = 0; g < kGoalTriesPerStart && used < params.max_attempts && !placed; ++g) {
        robot.goal = sample();
        ++used;
        if ((robot.goal[0] == robot.start[0] && robot.goal[1] == robot.start[1]) ||
            !isFree(body, robot.goal) || goals.clashes(body, robot.goal)) {
          continue;
        }
        if (connected) {
          const std::vector<int> there = gridOf(type).components(robot.goal.data());
          std::vector<int> common;
          std::set_intersection(reached.begin(), reached.end(), there.begin(), there.end(),
                                std::back_inserter(common));
          if (common.empty()) continue;
        }
        placed = true;
      }
    }
    if (!placed) {
      throw InputError("generate problem: the workspace is too crowded: placed " +
                       std::to_string(i) + " of " + std::to_string(params.count) +
                       " robots (robot " + robot.name + " found no collision-free, separated" +
                       (connected ? ", connected" : "") + " start and goal in " +
                       std::to_string(params.max_attempts) + " samples)");
    }
    starts.add(&body, robot.start);
    goals.add(&body, robot.goal);
    out.robots.push_back(std::move(robot));
  }

  // The problem file.
  const fs::path dir = fs::path(out_file).parent_path();
  const std::string name = params.name.empty() ? fs::path(params.workspace).stem().string() + "-" +
                                                     std::to_string(params.count)
                                               : params.name;
  std::ostringstream y;
  y << "# " << params.count << " robots (types round-robin:";
  for (const RobotType& t : types) y << " " << t.stem;
  y << "), placed by `mrmp generate problem` with seed " << params.seed << ".\n";
  y << "name: " << quoted(name) << "\n";
  y << "workspace:\n";
  if (map) {
    y << "  map: " << quoted(relativeTo(params.workspace, dir)) << "\n";
  } else {
    y << "  meshes:\n    - {file: " << quoted(relativeTo(params.workspace, dir)) << "}\n";
    y << "  bounds: " << numbers({ws.min_x, ws.min_y, ws.max_x, ws.max_y}) << "\n";
  }
  y << "robots:\n";
  for (const GeneratedRobot& r : out.robots) {
    y << "  - {name: " << quoted(r.name) << ", urdf: " << quoted(relativeTo(r.urdf, dir))
      << ", start: " << numbers(r.start) << ", goal: " << numbers(r.goal) << "}\n";
  }
  y << "rotation: " << (rotation ? "true" : "false") << "\n";
  y << "roadmap:\n  kind: " << params.roadmap << "\n";
  if (lattice) {
    y << "  spacing: " << number(lat.h) << "\n  origin: " << numbers({lat.ox, lat.oy}) << "\n";
  } else {
    y << "  vertices: " << params.vertices << "\n";
    if (params.roadmap == "prm") y << "  k: " << params.k << "\n";
    y << "  seed: " << params.seed << "\n";
  }
  y << "edge_check: " << (params.edge_check == EdgeCheck::Swept ? "swept" : "midpoint") << "\n";
  out.yaml = y.str();
  return out;
}

void saveGeneratedProblem(const GeneratedProblem& problem, const std::string& out_file) {
  std::ofstream f(out_file, std::ios::binary);
  if (!f) throw InputError("cannot write " + out_file);
  f << problem.yaml;
  f.flush();
  if (!f) throw InputError("cannot write " + out_file);
}

}  // namespace mrmp
