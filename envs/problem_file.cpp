#include "envs/problem_file.hpp"

#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cmath>
#include <filesystem>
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

// Typed access to YAML nodes with errors that name the file, line and key.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)), dir_(fs::path(file_).parent_path()) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& what) const {
    throw ParseError(file_, at.Mark().line >= 0 ? at.Mark().line + 1 : 0, what);
  }
  void keys(const YAML::Node& map, const std::string& where,
            const std::set<std::string>& known) const {
    if (!map.IsMap()) fail(map, where + " must be a mapping");
    for (const auto& kv : map) {
      const std::string k = kv.first.as<std::string>();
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
  return meshWorkspace(meshes, bounds);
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
  const Reader rd(path);
  if (!fs::exists(path)) throw ParseError(path, 0, "cannot open file");
  YAML::Node doc;
  try {
    doc = YAML::LoadFile(path);
  } catch (const YAML::ParserException& e) {
    throw ParseError(path, e.mark.line + 1, "malformed YAML: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw ParseError(path, 0, e.what());
  }
  if (!doc || doc.IsNull()) throw ParseError(path, 0, "empty file");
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
  for (const auto& r : doc["robots"]) {
    rd.keys(r, "a robot", {"name", "urdf", "start", "goal"});
    RobotEntry e;
    e.line = r.Mark().line + 1;
    e.name = r["name"] ? rd.text(r["name"], "robot name") : "robot" + std::to_string(robots.size());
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
  prm.star = p.roadmap_kind == "prmstar";
  if (rm["vertices"]) prm.vertices = rd.count(rm["vertices"], "roadmap.vertices");
  if (rm["k"]) prm.k = unsigned(rd.count(rm["k"], "roadmap.k"));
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
  if (lattice) {
    lp.spacing = rm["spacing"] ? rd.positive(rm["spacing"], "roadmap.spacing") : 1.0;
    std::vector<double> origin = {ws.min_x, ws.min_y};
    if (rm["origin"]) origin = rd.numbers(rm["origin"], "roadmap.origin", 2, 2);
    lp.origin_x = origin[0];
    lp.origin_y = origin[1];
    lp.points_x = int(std::floor((ws.max_x - lp.origin_x) / lp.spacing + 1e-9)) + 1;
    lp.points_y = int(std::floor((ws.max_y - lp.origin_y) / lp.spacing + 1e-9)) + 1;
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
  p.conflicts =
      std::make_unique<RoadmapConflictChecker>(p.instance, p.bodies, p.edge_check, termination);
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
