#include "envs/problem_file.hpp"

#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <set>

#include "envs/fcl_geometric_model.hpp"
#include "envs/mesh_workspace.hpp"
#include "envs/movingai.hpp"
#include "envs/roadmap_conflict_checker.hpp"
#include "geometry/swept.hpp"
#include "mrmp/error.hpp"
#include "roadmaps/ompl_lattice_roadmap.hpp"
#include "roadmaps/prm_roadmap.hpp"
#include "robots/urdf_robot.hpp"

namespace mrmp {
namespace {

namespace fs = std::filesystem;

// `text` with control characters written as \xNN: messages are one line, and they quote keys,
// values and yaml-cpp's own messages (which quote the character it stumbled on) as they are.
std::string printable(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u != 0x7f) {
      out += c;
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", unsigned(u));
      out += hex;
    }
  }
  return out;
}

// Typed access to YAML nodes with errors that name the file, line and key.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)), dir_(fs::path(file_).parent_path()) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& what) const {
    throw ParseError(file_, at.Mark().line >= 0 ? at.Mark().line + 1 : 0, printable(what));
  }
  [[noreturn]] void overBudget(const YAML::Node& at, const std::string& what) const {
    const int line = at.Mark().line >= 0 ? at.Mark().line + 1 : 0;
    throw BudgetError(file_ + (line > 0 ? ":" + std::to_string(line) : "") + ": " +
                      printable(what));
  }
  void keys(const YAML::Node& map, const std::string& where,
            const std::set<std::string>& known) const {
    if (!map.IsMap()) fail(map, where + " must be a mapping");
    for (const auto& kv : map) {
      // as<std::string>() throws YAML::BadConversion for a key like [a, b] or {a: 1}.
      if (!kv.first.IsScalar()) fail(kv.first, "a key in " + where + " must be a string");
      const std::string k = kv.first.Scalar();
      if (!known.count(k)) {
        std::string list;
        for (const auto& n : known) list += (list.empty() ? "" : ", ") + n;
        fail(kv.first, "unknown key '" + k + "' in " + where + " (known: " + list + ")");
      }
    }
  }
  double number(const YAML::Node& n, const std::string& key) const {
    try {
      const double v = n.as<double>();
      if (!std::isfinite(v)) fail(n, key + " must be finite");
      return v;
    } catch (const YAML::Exception&) {
      fail(n, key + " must be a number");
    }
  }
  double positive(const YAML::Node& n, const std::string& key) const {
    const double v = number(n, key);
    if (v <= 0) fail(n, key + " must be positive");
    return v;
  }
  std::uint64_t count(const YAML::Node& n, const std::string& key) const {
    try {
      const long long v = n.as<long long>();
      if (v < 0) fail(n, key + " must not be negative");
      return std::uint64_t(v);
    } catch (const YAML::Exception&) {
      fail(n, key + " must be an integer");
    }
  }
  bool boolean(const YAML::Node& n, const std::string& key) const {
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      fail(n, key + " must be true or false");
    }
  }
  std::string text(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key + " must be a string");
    return n.as<std::string>();
  }
  std::vector<double> numbers(const YAML::Node& n, const std::string& key, std::size_t lo,
                              std::size_t hi) const {
    if (!n.IsSequence() || n.size() < lo || n.size() > hi) {
      fail(n, key + " must be a list of " + std::to_string(lo) +
                  (hi > lo ? " to " + std::to_string(hi) : "") + " numbers");
    }
    std::vector<double> out;
    for (const auto& x : n) out.push_back(number(x, key));
    return out;
  }
  std::string file(const YAML::Node& n, const std::string& key) const {
    const fs::path p = text(n, key);
    const fs::path full = p.is_absolute() ? p : dir_ / p;
    if (!fs::exists(full)) fail(n, key + ": no such file " + full.string());
    return full.string();
  }
  const std::string& name() const { return file_; }

 private:
  std::string file_;
  fs::path dir_;
};

// yaml-cpp keeps every entry of a mapping but answers node["key"] with the first one: a repeated
// key would silently lose its second value. `where` names the node in messages.
void checkUniqueKeys(const Reader& rd, const YAML::Node& node, const std::string& where,
                     int depth = 0) {
  if (depth > 64) rd.fail(node, where + " is nested too deeply");
  if (node.IsMap()) {
    std::map<std::string, int> first_line;
    for (const auto& kv : node) {
      if (!kv.first.IsScalar()) continue;  // rejected as an unknown key where it is read
      const std::string& key = kv.first.Scalar();
      const auto [it, fresh] = first_line.emplace(key, kv.first.Mark().line + 1);
      if (!fresh) {
        rd.fail(kv.first, "duplicate key '" + key + "' in " + where + " (first on line " +
                              std::to_string(it->second) + ")");
      }
      checkUniqueKeys(rd, kv.second, depth == 0 ? key : where + "." + key, depth + 1);
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      checkUniqueKeys(rd, node[i], where + "[" + std::to_string(i) + "]", depth + 1);
    }
  }
}

// A predicted count held in a double, as an integer (saturating).
std::uint64_t toCount(double v) {
  if (!(v < 18446744073709551615.0)) return std::numeric_limits<std::uint64_t>::max();
  return v > 0 ? std::uint64_t(v) : 0;
}

EdgeCheck edgeCheck(const Reader& rd, const YAML::Node& n) {
  const std::string s = rd.text(n, "edge_check");
  if (s == "midpoint") return EdgeCheck::Midpoint;
  if (s == "swept") return EdgeCheck::Swept;
  rd.fail(n, "edge_check must be midpoint or swept");
}

Workspace readWorkspace(const Reader& rd, const YAML::Node& ws) {
  rd.keys(ws, "workspace", {"map", "meshes", "bounds"});
  if (ws["map"]) {
    if (ws["meshes"]) rd.fail(ws, "workspace takes a map or meshes, not both");
    const GridMap map = loadMovingAiMap(rd.file(ws["map"], "workspace.map"));
    Workspace w = gridWorkspace(map);
    if (ws["bounds"]) rd.fail(ws["bounds"], "workspace.bounds comes from the map");
    return w;
  }
  if (!ws["bounds"]) rd.fail(ws, "workspace needs bounds: [min_x, min_y, max_x, max_y]");
  const auto b = rd.numbers(ws["bounds"], "workspace.bounds", 4, 4);
  WorkspaceBounds bounds;
  bounds.min_x = b[0];
  bounds.min_y = b[1];
  bounds.max_x = b[2];
  bounds.max_y = b[3];
  std::vector<MeshObstacle> meshes;
  if (ws["meshes"]) {
    if (!ws["meshes"].IsSequence()) rd.fail(ws["meshes"], "workspace.meshes must be a list");
    for (const auto& m : ws["meshes"]) {
      rd.keys(m, "a workspace mesh", {"file", "pose", "scale"});
      MeshObstacle o;
      if (!m["file"]) rd.fail(m, "a workspace mesh needs a file");
      o.file = rd.file(m["file"], "mesh file");
      if (m["pose"]) {
        const auto p = rd.numbers(m["pose"], "mesh pose", 4, 4);
        o.pose = Eigen::Isometry3d::Identity();
        o.pose.translate(Eigen::Vector3d(p[0], p[1], p[2]));
        o.pose.rotate(Eigen::AngleAxisd(p[3], Eigen::Vector3d::UnitZ()));
      }
      if (m["scale"]) {
        const auto s = rd.numbers(m["scale"], "mesh scale", 3, 3);
        o.scale = Eigen::Vector3d(s[0], s[1], s[2]);
      }
      meshes.push_back(o);
    }
  }
  try {
    return meshWorkspace(meshes, bounds);
  } catch (const ParseError&) {
    throw;  // names the mesh file and line
  } catch (const InputError& e) {
    rd.fail(ws, e.what());  // bad bounds, pose or scale: name the problem file
  }
}

struct RobotEntry {
  std::string name;
  std::string urdf;
  std::vector<double> start, goal;
  int line = 0;
};

}  // namespace

RobotProblem loadProblemFile(const std::string& path, std::optional<EdgeCheck> edge_check,
                             const Termination* termination) {
  ProblemFileOptions options;
  options.edge_check = edge_check;
  options.termination = termination;
  return loadProblemFile(path, options);
}

RobotProblem loadProblemFile(const std::string& path, const ProblemFileOptions& options) {
  const std::optional<EdgeCheck> edge_check = options.edge_check;
  const Termination* termination = options.termination;
  const BuildBudget& budget = options.budget;
  const Reader rd(path);
  if (!fs::exists(path)) throw ParseError(path, 0, "cannot open file");
  YAML::Node doc;
  try {
    doc = YAML::LoadFile(path);
  } catch (const YAML::ParserException& e) {
    throw ParseError(path, e.mark.line + 1, "malformed YAML: " + printable(e.msg));
  } catch (const YAML::Exception& e) {
    throw ParseError(path, 0, printable(e.what()));
  }
  if (!doc || doc.IsNull()) throw ParseError(path, 0, "empty file");
  checkUniqueKeys(rd, doc, "the problem");
  rd.keys(doc, "the problem",
          {"name", "workspace", "robots", "rotation", "roadmap", "edge_check", "tolerances"});
  const auto t0 = std::chrono::steady_clock::now();
  RobotProblem p;
  p.name = doc["name"] ? rd.text(doc["name"], "name") : fs::path(path).stem().string();
  if (!doc["workspace"]) rd.fail(doc, "missing key 'workspace'");
  p.workspace = readWorkspace(rd, doc["workspace"]);
  const bool rotation = doc["rotation"] ? rd.boolean(doc["rotation"], "rotation") : true;
  const ConfigSpace space = rotation ? ConfigSpace::SE2 : ConfigSpace::R2;
  const std::size_t dim = rotation ? 3 : 2;
  p.edge_check = doc["edge_check"] ? edgeCheck(rd, doc["edge_check"]) : EdgeCheck::Midpoint;
  if (edge_check) p.edge_check = *edge_check;
  CollisionTolerances tol;
  if (doc["tolerances"]) {
    rd.keys(doc["tolerances"], "tolerances", {"obstacle", "robot"});
    if (doc["tolerances"]["obstacle"])
      tol.obstacle = rd.positive(doc["tolerances"]["obstacle"], "tolerances.obstacle");
    if (doc["tolerances"]["robot"])
      tol.robot = rd.positive(doc["tolerances"]["robot"], "tolerances.robot");
  }

  // Robots.
  if (!doc["robots"] || !doc["robots"].IsSequence() || doc["robots"].size() == 0) {
    rd.fail(doc, "'robots' must be a non-empty list");
  }
  std::vector<RobotEntry> robots;
  std::map<std::string, int> name_lines;
  for (const auto& r : doc["robots"]) {
    rd.keys(r, "a robot", {"name", "urdf", "start", "goal"});
    RobotEntry e;
    e.line = r.Mark().line + 1;
    e.name = r["name"] ? rd.text(r["name"], "robot name") : "robot" + std::to_string(robots.size());
    if (printable(e.name) != e.name) {
      rd.fail(r["name"], "robot name must not hold control characters (messages name robots)");
    }
    if (const auto [it, fresh] = name_lines.emplace(e.name, e.line); !fresh) {
      rd.fail(r["name"] ? r["name"] : r, "robot name '" + e.name +
                                             "' is used twice (first on line " +
                                             std::to_string(it->second) + ")");
    }
    if (!r["urdf"] || !r["start"] || !r["goal"])
      rd.fail(r, "robot " + e.name + " needs urdf, start and goal");
    e.urdf = fs::weakly_canonical(rd.file(r["urdf"], "urdf")).string();
    e.start = rd.numbers(r["start"], "start of " + e.name, 2, dim);
    e.goal = rd.numbers(r["goal"], "goal of " + e.name, 2, dim);
    e.start.resize(dim, 0.0);
    e.goal.resize(dim, 0.0);
    robots.push_back(std::move(e));
  }

  // Roadmap parameters.
  const YAML::Node rm = doc["roadmap"];
  if (!rm) rd.fail(doc, "missing key 'roadmap'");
  rd.keys(rm, "roadmap",
          {"kind", "vertices", "k", "max_edge_length", "seed", "spacing", "origin", "speed",
           "angular_speed"});
  p.roadmap_kind = rm["kind"] ? rd.text(rm["kind"], "roadmap.kind") : "prm";
  if (p.roadmap_kind != "prm" && p.roadmap_kind != "prmstar" && p.roadmap_kind != "lattice") {
    rd.fail(rm["kind"], "roadmap.kind must be prm, prmstar or lattice");
  }
  const bool lattice = p.roadmap_kind == "lattice";
  PrmParams prm;
  prm.termination = termination;
  prm.budget = budget;
  prm.star = p.roadmap_kind == "prmstar";
  if (rm["vertices"]) {
    prm.vertices = rd.count(rm["vertices"], "roadmap.vertices");
    if (prm.vertices == 0) rd.fail(rm["vertices"], "roadmap.vertices must be positive");
  }
  if (rm["k"]) {
    if (prm.star) rd.fail(rm["k"], "roadmap.k is for prm roadmaps (prmstar chooses its own)");
    const std::uint64_t k = rd.count(rm["k"], "roadmap.k");
    if (k == 0) rd.fail(rm["k"], "roadmap.k must be positive");
    if (k > std::numeric_limits<unsigned>::max()) rd.fail(rm["k"], "roadmap.k is too large");
    prm.k = unsigned(k);
  }
  if (rm["max_edge_length"])
    prm.max_edge_length = rd.number(rm["max_edge_length"], "roadmap.max_edge_length");
  if (rm["seed"]) prm.seed = rd.count(rm["seed"], "roadmap.seed");
  EdgeTiming timing;
  if (rm["speed"]) timing.speed = rd.positive(rm["speed"], "roadmap.speed");
  if (rm["angular_speed"])
    timing.angular_speed = rd.positive(rm["angular_speed"], "roadmap.angular_speed");
  for (const char* k : {"spacing", "origin"}) {
    if (rm[k] && !lattice) rd.fail(rm[k], std::string("roadmap.") + k + " is for lattice roadmaps");
  }
  for (const char* k : {"vertices", "k", "max_edge_length", "seed"}) {
    if (rm[k] && lattice) rd.fail(rm[k], std::string("roadmap.") + k + " is for prm roadmaps");
  }
  if (lattice && rotation) rd.fail(rm, "lattice roadmaps are R2: set rotation: false");
  const Workspace& ws = p.workspace;
  LatticeRoadmapParams lp;
  lp.termination = termination;
  lp.budget = budget;
  if (lattice) {
    lp.spacing = rm["spacing"] ? rd.positive(rm["spacing"], "roadmap.spacing") : 1.0;
    std::vector<double> origin = {ws.min_x, ws.min_y};
    if (rm["origin"]) origin = rd.numbers(rm["origin"], "roadmap.origin", 2, 2);
    lp.origin_x = origin[0];
    lp.origin_y = origin[1];
  }

  // Sizes against the budget, before anything is built (counted in doubles: no wrapping).
  std::set<std::string> urdfs;
  for (const RobotEntry& e : robots) urdfs.insert(e.urdf);
  const std::uint64_t types = urdfs.size();
  const std::string per_type =
      types > 1 ? " for " + std::to_string(types) + " robot types (one roadmap each)" : "";
  if (lattice) {
    const YAML::Node at = rm["spacing"] ? rm["spacing"] : rm;
    const double nx = std::floor((ws.max_x - lp.origin_x) / lp.spacing + 1e-9) + 1;
    const double ny = std::floor((ws.max_y - lp.origin_y) / lp.spacing + 1e-9) + 1;
    if (!(nx >= 1) || !(ny >= 1)) {
      rd.fail(rm["origin"] ? rm["origin"] : rm, "roadmap.origin lies beyond the workspace bounds");
    }
    const std::uint64_t points = toCount(nx * ny * double(types));
    if (points > budget.max_vertices) {
      rd.overBudget(at, "roadmap.spacing " + (rm["spacing"] ? rm["spacing"].Scalar() : "1") +
                            per_type + " gives " + aboutCount(points) +
                            " lattice points, over the budget of " +
                            groupThousands(budget.max_vertices));
    }
    if (nx >= double(std::numeric_limits<int>::max()) ||
        ny >= double(std::numeric_limits<int>::max())) {
      rd.fail(at, "roadmap.spacing gives too many lattice points along an axis");
    }
    lp.points_x = int(nx);
    lp.points_y = int(ny);
  } else {
    const YAML::Node at = rm["vertices"] ? rm["vertices"] : rm;
    const std::uint64_t vertices = saturatingMultiply(prm.vertices, types);
    if (vertices > budget.max_vertices) {
      rd.overBudget(
          at, "roadmap.vertices " + groupThousands(prm.vertices) +
                  (types > 1 ? per_type + " is " + groupThousands(vertices) +
                                   " roadmap vertices, over the budget of " +
                                   groupThousands(budget.max_vertices)
                             : " is over the budget of " + groupThousands(budget.max_vertices) +
                                   " roadmap vertices"));
    }
    // Each new vertex tries k neighbours; PRM* takes k = ceil(e (1 + 1/d) log n).
    const double e_const = 2.718281828459045 * (1.0 + 1.0 / double(dim));
    const std::uint64_t k =
        prm.star ? std::uint64_t(std::ceil(e_const * std::log(double(prm.vertices)))) : prm.k;
    const std::uint64_t edges = saturatingMultiply(vertices, k);
    if (edges > budget.max_edges) {
      rd.overBudget(prm.star || !rm["k"] ? at : rm["k"],
                    "roadmap.vertices " + groupThousands(prm.vertices) + " with k " +
                        std::to_string(k) + per_type + " give " + aboutCount(edges) +
                        " roadmap edges, over the budget of " + groupThousands(budget.max_edges));
    }
  }

  // One body and one roadmap per URDF file.
  std::map<std::string, std::shared_ptr<const RobotBody>> bodies;
  std::map<std::string, std::vector<std::size_t>> members;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const RobotEntry& e = robots[i];
    if (!bodies.count(e.urdf)) {
      RobotModel model = loadUrdf(e.urdf);
      bodies[e.urdf] =
          std::make_shared<const RobotBody>(model.name, std::move(model.shapes), space, tol);
    }
    members[e.urdf].push_back(i);
  }
  p.num_types = int(bodies.size());
  p.instance.agents.resize(robots.size());
  p.bodies.resize(robots.size());
  ConfigBounds cb{ws.min_x, ws.max_x, ws.min_y, ws.max_y};
  for (const auto& [urdf, idx] : members) {
    const RobotBody& body = *bodies[urdf];
    const ObstacleSet& obstacles = *ws.obstacles;
    StateValidity state_valid = [&](const double* c) {
      if (c[0] < ws.min_x || c[0] > ws.max_x || c[1] < ws.min_y || c[1] > ws.max_y) return false;
      return !obstacles.collides(body.obstacleBody(), body.pose(c));
    };
    MotionValidity motion_valid = [&](const double* a, const double* b) {
      return !sweptCollide(obstacles, body.obstacleBody(), body.pose(a), body.pose(b));
    };
    std::vector<std::vector<double>> required;
    for (std::size_t i : idx) {
      for (const auto* c : {&robots[i].start, &robots[i].goal}) {
        if (!state_valid(c->data())) {
          throw InputError(rd.name() + ":" + std::to_string(robots[i].line) + ": robot " +
                           robots[i].name + ": " + (c == &robots[i].start ? "start" : "goal") +
                           " collides with an obstacle or lies outside the workspace");
        }
        required.push_back(*c);
      }
    }
    std::vector<VertexId> ids;
    std::shared_ptr<const Roadmap> roadmap;
    if (lattice) {
      roadmap =
          std::make_shared<const Roadmap>(buildOmplLatticeRoadmap(lp, state_valid, &motion_valid));
      for (std::size_t j = 0; j < required.size(); ++j) {
        const double fx = (required[j][0] - lp.origin_x) / lp.spacing;
        const double fy = (required[j][1] - lp.origin_y) / lp.spacing;
        const VertexId v =
            std::abs(fx - std::round(fx)) < 1e-6 && std::abs(fy - std::round(fy)) < 1e-6
                ? roadmap->latticeVertex(int(std::lround(fx)), int(std::lround(fy)))
                : kNoVertex;
        const RobotEntry& e = robots[idx[j / 2]];
        if (v == kNoVertex) {
          throw InputError(rd.name() + ":" + std::to_string(e.line) + ": robot " + e.name + ": " +
                           (j % 2 ? "goal" : "start") + " is not a vertex of the lattice");
        }
        ids.push_back(v);
      }
    } else {
      roadmap = std::make_shared<const Roadmap>(
          buildPrmRoadmapWith(space, cb, state_valid, motion_valid, prm, timing, required));
      for (std::size_t j = 0; j < required.size(); ++j) ids.push_back(VertexId(j));
    }
    const auto comp = connectedComponents(*roadmap, termination);
    for (std::size_t m = 0; m < idx.size(); ++m) {
      const RobotEntry& e = robots[idx[m]];
      Agent& a = p.instance.agents[idx[m]];
      a.roadmap = roadmap;
      a.start = ids[2 * m];
      a.goal = ids[2 * m + 1];
      a.name = e.name;
      if (comp[a.start] != comp[a.goal]) {
        throw InputError(rd.name() + ":" + std::to_string(e.line) + ": robot " + e.name +
                         ": the roadmap does not connect its start to its goal (try more "
                         "vertices, a larger k or a finer lattice)");
      }
      p.bodies[idx[m]] = bodies[urdf];
    }
  }
  checkInstance(p.instance);
  try {
    p.conflicts = std::make_unique<RoadmapConflictChecker>(p.instance, p.bodies, p.edge_check,
                                                           termination, budget);
  } catch (const BudgetError& e) {
    throw BudgetError(rd.name() + ": " + e.what());
  }
  p.geometry = std::make_unique<FclGeometricModel>(p.workspace, p.bodies);

  // Robots that collide at their starts, or at their goals, make the problem unsolvable.
  for (int end = 0; end < 2; ++end) {
    Solution still;
    for (const Agent& a : p.instance.agents) still.push_back({{end ? a.goal : a.start, 0}});
    if (const auto c = p.conflicts->firstConflict(still)) {
      throw InputError(rd.name() + ": robots " + p.instance.agents[c->a].name + " and " +
                       p.instance.agents[c->b].name + " collide at their " +
                       (end ? "goals" : "starts"));
    }
  }
  p.build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return p;
}

}  // namespace mrmp
