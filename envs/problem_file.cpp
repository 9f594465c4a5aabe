#include "mrmp/envs/problem_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <set>

#include "mrmp/error.hpp"
#include "mrmp/printable.hpp"

namespace mrmp {
namespace {

namespace fs = std::filesystem;

// Typed access to YAML nodes with errors that name the file, line and key.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)), dir_(fs::path(file_).parent_path()) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& what) const {
    throw ParseError(file_, at.Mark().line >= 0 ? at.Mark().line + 1 : 0, printable(what));
  }
  static int line(const YAML::Node& at) { return at.Mark().line >= 0 ? at.Mark().line + 1 : 0; }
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

EdgeCheck edgeCheck(const Reader& rd, const YAML::Node& n) {
  const std::string s = rd.text(n, "edge_check");
  if (s == "midpoint") return EdgeCheck::Midpoint;
  if (s == "swept") return EdgeCheck::Swept;
  rd.fail(n, "edge_check must be midpoint or swept");
}

WorkspaceSpec readWorkspace(const Reader& rd, const YAML::Node& ws) {
  rd.keys(ws, "workspace", {"map", "meshes", "bounds"});
  WorkspaceSpec w;
  w.line = Reader::line(ws);
  if (ws["map"]) {
    if (ws["meshes"]) rd.fail(ws, "workspace takes a map or meshes, not both");
    w.map_file = rd.file(ws["map"], "workspace.map");
    if (ws["bounds"]) rd.fail(ws["bounds"], "workspace.bounds comes from the map");
    return w;
  }
  if (!ws["bounds"]) rd.fail(ws, "workspace needs bounds: [min_x, min_y, max_x, max_y]");
  const auto b = rd.numbers(ws["bounds"], "workspace.bounds", 4, 4);
  w.bounds.min_x = b[0];
  w.bounds.min_y = b[1];
  w.bounds.max_x = b[2];
  w.bounds.max_y = b[3];
  if (!ws["meshes"]) return w;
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
    w.meshes.push_back(o);
  }
  return w;
}

AgentSpec readRobot(const Reader& rd, const YAML::Node& r, std::size_t index, std::size_t dim,
                    std::map<std::string, int>& name_lines) {
  rd.keys(r, "a robot", {"name", "urdf", "start", "goal"});
  AgentSpec e;
  e.source = rd.name();
  e.line = r.Mark().line + 1;
  e.name = r["name"] ? rd.text(r["name"], "robot name") : "robot" + std::to_string(index);
  if (printable(e.name) != e.name) {
    rd.fail(r["name"], "robot name must not hold control characters (messages name robots)");
  }
  if (const auto [it, fresh] = name_lines.emplace(e.name, e.line); !fresh) {
    rd.fail(r["name"] ? r["name"] : r, "robot name '" + e.name + "' is used twice (first on line " +
                                           std::to_string(it->second) + ")");
  }
  if (!r["urdf"] || !r["start"] || !r["goal"]) {
    rd.fail(r, "robot " + e.name + " needs urdf, start and goal");
  }
  e.robot.urdf = fs::weakly_canonical(rd.file(r["urdf"], "urdf")).string();
  e.start = rd.numbers(r["start"], "start of " + e.name, 2, dim);
  e.goal = rd.numbers(r["goal"], "goal of " + e.name, 2, dim);
  e.start.resize(dim, 0.0);
  e.goal.resize(dim, 0.0);
  return e;
}

std::vector<AgentSpec> readRobots(const Reader& rd, const YAML::Node& doc, std::size_t dim) {
  if (!doc["robots"] || !doc["robots"].IsSequence() || doc["robots"].size() == 0) {
    rd.fail(doc, "'robots' must be a non-empty list");
  }
  std::vector<AgentSpec> robots;
  std::map<std::string, int> name_lines;
  for (const auto& r : doc["robots"]) {
    robots.push_back(readRobot(rd, r, robots.size(), dim, name_lines));
  }
  return robots;
}

RoadmapKind roadmapKind(const Reader& rd, const YAML::Node& rm) {
  const std::string kind = rm["kind"] ? rd.text(rm["kind"], "roadmap.kind") : "prm";
  if (kind == "prm") return RoadmapKind::Prm;
  if (kind == "prmstar") return RoadmapKind::PrmStar;
  if (kind == "lattice") return RoadmapKind::Lattice;
  rd.fail(rm["kind"], "roadmap.kind must be prm, prmstar or lattice");
}

// The keys of one roadmap kind given for another are errors at their line.
void checkRoadmapKeys(const Reader& rd, const YAML::Node& rm, bool lattice, bool rotation) {
  for (const char* k : {"spacing", "origin"}) {
    if (rm[k] && !lattice) rd.fail(rm[k], std::string("roadmap.") + k + " is for lattice roadmaps");
  }
  for (const char* k : {"vertices", "k", "max_edge_length", "seed"}) {
    if (rm[k] && lattice) rd.fail(rm[k], std::string("roadmap.") + k + " is for prm roadmaps");
  }
  if (lattice && rotation) rd.fail(rm, "lattice roadmaps are R2: set rotation: false");
}

void readPrmKeys(const Reader& rd, const YAML::Node& rm, RoadmapSpec& spec) {
  if (rm["vertices"]) {
    spec.vertices = rd.count(rm["vertices"], "roadmap.vertices");
    if (spec.vertices == 0) rd.fail(rm["vertices"], "roadmap.vertices must be positive");
    spec.lines.vertices = Reader::line(rm["vertices"]);
  }
  if (rm["k"]) {
    if (spec.kind == RoadmapKind::PrmStar) {
      rd.fail(rm["k"], "roadmap.k is for prm roadmaps (prmstar chooses its own)");
    }
    const std::uint64_t k = rd.count(rm["k"], "roadmap.k");
    if (k == 0) rd.fail(rm["k"], "roadmap.k must be positive");
    if (k > std::numeric_limits<unsigned>::max()) rd.fail(rm["k"], "roadmap.k is too large");
    spec.k = unsigned(k);
    spec.lines.k = Reader::line(rm["k"]);
  }
  if (rm["max_edge_length"]) {
    spec.max_edge_length = rd.number(rm["max_edge_length"], "roadmap.max_edge_length");
  }
  if (rm["seed"]) spec.seed = rd.count(rm["seed"], "roadmap.seed");
}

RoadmapSpec readRoadmap(const Reader& rd, const YAML::Node& doc, bool rotation) {
  const YAML::Node rm = doc["roadmap"];
  if (!rm) rd.fail(doc, "missing key 'roadmap'");
  rd.keys(rm, "roadmap",
          {"kind", "vertices", "k", "max_edge_length", "seed", "spacing", "origin", "speed",
           "angular_speed"});
  RoadmapSpec spec;
  spec.lines.roadmap = Reader::line(rm);
  spec.kind = roadmapKind(rd, rm);
  readPrmKeys(rd, rm, spec);
  if (rm["speed"]) spec.speed = rd.positive(rm["speed"], "roadmap.speed");
  if (rm["angular_speed"]) {
    spec.angular_speed = rd.positive(rm["angular_speed"], "roadmap.angular_speed");
  }
  const bool lattice = spec.kind == RoadmapKind::Lattice;
  checkRoadmapKeys(rd, rm, lattice, rotation);
  if (lattice && rm["spacing"]) {
    spec.spacing = rd.positive(rm["spacing"], "roadmap.spacing");
    spec.lines.spacing = Reader::line(rm["spacing"]);
  }
  if (lattice && rm["origin"]) {
    const auto origin = rd.numbers(rm["origin"], "roadmap.origin", 2, 2);
    spec.origin = std::array<double, 2>{origin[0], origin[1]};
    spec.lines.origin = Reader::line(rm["origin"]);
  }
  return spec;
}

CollisionTolerances readTolerances(const Reader& rd, const YAML::Node& doc) {
  CollisionTolerances tol;
  const YAML::Node t = doc["tolerances"];
  if (!t) return tol;
  rd.keys(t, "tolerances", {"obstacle", "robot"});
  if (t["obstacle"]) tol.obstacle = rd.positive(t["obstacle"], "tolerances.obstacle");
  if (t["robot"]) tol.robot = rd.positive(t["robot"], "tolerances.robot");
  return tol;
}

YAML::Node loadDocument(const std::string& path) {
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
  return doc;
}

}  // namespace

ProblemSpec parseProblemFile(const std::string& path) {
  const Reader rd(path);
  const YAML::Node doc = loadDocument(path);
  checkUniqueKeys(rd, doc, "the problem");
  rd.keys(doc, "the problem",
          {"name", "workspace", "robots", "rotation", "roadmap", "edge_check", "tolerances"});
  ProblemSpec spec;
  spec.source = path;
  spec.name = doc["name"] ? rd.text(doc["name"], "name") : fs::path(path).stem().string();
  if (!doc["workspace"]) rd.fail(doc, "missing key 'workspace'");
  spec.workspace = readWorkspace(rd, doc["workspace"]);
  spec.rotation = doc["rotation"] ? rd.boolean(doc["rotation"], "rotation") : true;
  if (doc["edge_check"]) spec.edge_check = edgeCheck(rd, doc["edge_check"]);
  spec.tolerances = readTolerances(rd, doc);
  spec.agents = readRobots(rd, doc, spec.rotation ? 3 : 2);
  spec.roadmap = readRoadmap(rd, doc, spec.rotation);
  return spec;
}

}  // namespace mrmp
