// The robot problems of a sweep file (`problems:`) and its representation axis (`roadmaps:`).

#include <algorithm>
#include <limits>
#include <map>
#include <numeric>
#include <system_error>

#include "mrmp/envs/problem_file.hpp"
#include "mrmp/envs/problem_generator.hpp"
#include "mrmp/experiments/sweep_reader.hpp"

namespace mrmp {

std::string roadmapKindName(RoadmapKind kind) {
  switch (kind) {
    case RoadmapKind::Grid:
      return "grid";
    case RoadmapKind::Prm:
      return "prm";
    case RoadmapKind::PrmStar:
      return "prm_star";
    case RoadmapKind::Lattice:
      return "lattice";
  }
  return "grid";
}

std::string RoadmapVariant::kindName() const { return roadmapKindName(kind); }

std::string RoadmapVariant::paramsText() const {
  switch (kind) {
    case RoadmapKind::Grid:
    case RoadmapKind::Lattice:
      return "resolution=" + std::to_string(resolution);
    case RoadmapKind::Prm:
      return "vertices=" + std::to_string(vertices) + ";k=" + std::to_string(k) +
             ";seed=" + std::to_string(seed);
    case RoadmapKind::PrmStar:
      return "vertices=" + std::to_string(vertices) + ";seed=" + std::to_string(seed);
  }
  return {};
}

RoadmapSpec RoadmapVariant::apply(const RoadmapSpec& base) const {
  RoadmapSpec out = base;
  out.kind = kind;
  out.resolution = resolution;
  out.vertices = vertices;
  out.k = k;
  out.seed = seed;
  out.spacing = 1.0 / double(resolution);
  // The problem file's lines no longer hold these values: budget errors name the file only.
  out.lines = RoadmapSpecLines{};
  return out;
}

ProblemSpec loadSweepProblem(const SweepConfig& config, const ProblemEntry& problem,
                             const std::string& out_dir) {
  if (!problem.generator) return parseProblemFile(problem.file);
  ProblemGenParams g = *problem.generator;
  // Lattices need every start and goal on a lattice point of every resolution swept.
  int common = 0;
  for (const RoadmapVariant& v : config.roadmaps) {
    if (v.kind == RoadmapKind::Lattice) common = std::gcd(common, v.resolution);
  }
  if (common > 0) {
    g.roadmap = "lattice";
    g.spacing = 1.0 / double(common);
  }
  const std::filesystem::path dir = std::filesystem::path(out_dir) / "problems";
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir.string() + ": cannot create folder (" + ec.message() + ")");
  const std::string file = (dir / (g.name + ".yaml")).string();
  saveGeneratedProblem(generateProblem(g, file), file);
  return parseProblemFile(file);
}

namespace detail {
namespace {

/// A scalar or a non-empty list of whole numbers in [lo, hi], without repeats.
std::vector<long long> integers(const SweepReader& r, const YAML::Node& node,
                                const std::string& key, long long lo, long long hi) {
  std::vector<long long> out;
  const std::vector<YAML::Node> items =
      node.IsSequence() ? r.list(node, key) : std::vector<YAML::Node>{node};
  for (const YAML::Node& item : items) {
    const long long v = r.integer(item, key, lo, hi);
    if (std::find(out.begin(), out.end(), v) != out.end()) {
      r.fail(item, key, std::to_string(v) + " listed twice");
    }
    out.push_back(v);
  }
  return out;
}

RoadmapKind kindOf(const SweepReader& r, const YAML::Node& node, const std::string& key) {
  const std::string kind = r.text(node, key);
  if (kind == "grid") return RoadmapKind::Grid;
  if (kind == "prm") return RoadmapKind::Prm;
  if (kind == "prm_star" || kind == "prmstar") return RoadmapKind::PrmStar;
  if (kind == "lattice") return RoadmapKind::Lattice;
  r.fail(node, key, "unknown roadmap kind '" + kind + "' (known: grid, prm, prm_star, lattice)");
}

int lineOf(const YAML::Node& node) { return node.Mark().line >= 0 ? node.Mark().line + 1 : 0; }

ProblemEntry readProblemFile(const SweepReader& r, const YAML::Node& node, const std::string& key) {
  ProblemEntry e;
  const fs::path p = r.path(node, key);
  if (!fs::is_regular_file(p)) r.fail(node, key, "no such problem file: " + p.string());
  const ProblemSpec spec = parseProblemFile(p.string());  // names the problem file and line
  e.name = p.stem().string();
  e.file = p.string();
  e.robots = int(spec.agents.size());
  e.rotation = spec.rotation;
  e.mesh_workspace = spec.workspace.map_file.empty() && !spec.workspace.map;
  if (e.robots == 0) r.fail(node, key, p.string() + " has no robots");
  return e;
}

std::vector<ProblemEntry> readGenerator(const SweepReader& r, const YAML::Node& node,
                                        const std::string& key) {
  ProblemGenParams g;
  g.rotation = false;
  std::vector<long long> seeds = {1};
  std::string name;
  bool has_workspace = false, has_robots = false, has_count = false;
  for (const auto& [k, v] : r.entries(
           node, key,
           {"workspace", "bounds", "robots", "count", "seeds", "name", "rotation", "edge_check"})) {
    const std::string full = key + "." + k;
    if (k == "workspace") {
      const fs::path p = r.path(v, full);
      if (!fs::is_regular_file(p)) r.fail(v, full, "no such map or mesh file: " + p.string());
      g.workspace = p.string();
      has_workspace = true;
    } else if (k == "bounds") {
      const auto items = r.list(v, full);
      if (items.size() != 4) r.fail(v, full, "expected [min_x, min_y, max_x, max_y]");
      WorkspaceBounds b;
      b.min_x = r.number(items[0], full);
      b.min_y = r.number(items[1], full);
      b.max_x = r.number(items[2], full);
      b.max_y = r.number(items[3], full);
      if (!(b.max_x > b.min_x) || !(b.max_y > b.min_y)) r.fail(v, full, "max must exceed min");
      g.bounds = b;
    } else if (k == "robots") {
      for (const auto& item : r.list(v, full)) {
        const fs::path p = r.path(item, full);
        if (!fs::is_regular_file(p)) r.fail(item, full, "no such URDF file: " + p.string());
        g.robots.push_back(p.string());
      }
      has_robots = true;
    } else if (k == "count") {
      g.count = int(r.integer(v, full, 1, 10000));
      has_count = true;
    } else if (k == "seeds") {
      seeds = integers(r, v, full, 1, 1000000);
    } else if (k == "name") {
      name = r.text(v, full);
    } else if (k == "rotation") {
      const std::string b = r.text(v, full);
      if (b != "true" && b != "false") r.fail(v, full, "expected true or false, got '" + b + "'");
      g.rotation = b == "true";
    } else {
      const std::string e = r.text(v, full);
      if (e != "midpoint" && e != "swept") r.fail(v, full, "must be midpoint or swept");
      g.edge_check = e == "swept" ? EdgeCheck::Swept : EdgeCheck::Midpoint;
    }
  }
  if (!has_workspace) r.fail(node, key + ".workspace", "required");
  if (!has_robots) r.fail(node, key + ".robots", "required");
  if (!has_count) r.fail(node, key + ".count", "required");
  const bool map = fs::path(g.workspace).extension() == ".map";
  if (map && g.bounds) r.fail(node, key + ".bounds", "not allowed for a .map workspace");
  if (!map && !g.bounds) r.fail(node, key + ".bounds", "required for a mesh workspace");
  if (name.empty()) name = fs::path(g.workspace).stem().string() + "-" + std::to_string(g.count);
  std::vector<ProblemEntry> out;
  for (const long long seed : seeds) {
    ProblemEntry e;
    e.name = name;
    e.id = int(seed);
    e.robots = g.count;
    e.rotation = *g.rotation;
    e.mesh_workspace = !map;
    e.generator = g;
    e.generator->seed = std::uint64_t(seed);
    e.generator->name = name + "-" + std::to_string(seed);
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace

void readProblems(const SweepReader& r, const YAML::Node& node, SweepConfig& c) {
  const auto items = r.list(node, "problems");
  std::map<std::pair<std::string, int>, std::string> seen;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string key = "problems[" + std::to_string(i) + "]";
    std::vector<ProblemEntry> entries;
    if (items[i].IsScalar()) {
      entries.push_back(readProblemFile(r, items[i], key));
    } else {
      const auto kv = r.entries(items[i], key, {"file", "generator"});
      if (kv.size() != 1) r.fail(items[i], key, "expected {file: ...} or {generator: {...}}");
      if (kv[0].first == "file") {
        entries.push_back(readProblemFile(r, kv[0].second, key + ".file"));
      } else {
        entries = readGenerator(r, kv[0].second, key + ".generator");
      }
    }
    for (ProblemEntry& e : entries) {
      const std::string what = e.generator ? "generated" : e.file;
      const auto [it, fresh] = seen.emplace(std::make_pair(e.name, e.id), what);
      if (!fresh) {
        r.fail(items[i], key,
               "two problems named '" + e.name + "': " + it->second + " and " + what);
      }
      c.problems.push_back(std::move(e));
    }
  }
  std::sort(c.problems.begin(), c.problems.end(), [](const auto& a, const auto& b) {
    return std::tie(a.name, a.id) < std::tie(b.name, b.id);
  });
}

void readRoadmaps(const SweepReader& r, const YAML::Node& node, SweepConfig& c) {
  const auto items = r.list(node, "roadmaps");
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string key = "roadmaps[" + std::to_string(i) + "]";
    if (!items[i].IsMap() || !items[i]["kind"]) r.fail(items[i], key + ".kind", "required");
    const RoadmapKind kind = kindOf(r, items[i]["kind"], key + ".kind");
    const std::string name = roadmapKindName(kind);
    std::vector<std::string> allowed = {"kind"};
    if (kind == RoadmapKind::Grid || kind == RoadmapKind::Lattice) {
      allowed.push_back("resolution");
    } else {
      allowed.insert(allowed.end(), {"vertices", "seed", "seeds"});
      if (kind == RoadmapKind::Prm) allowed.push_back("k");
    }
    std::vector<long long> resolutions = {1}, vertices = {200}, ks = {10}, seeds = {1};
    bool seed_given = false;
    for (const auto& [k, v] : r.entries(items[i], key, {})) {
      const std::string full = key + "." + k;
      if (std::find(allowed.begin(), allowed.end(), k) == allowed.end()) {
        std::string known;
        for (const auto& a : allowed) known += (known.empty() ? "" : ", ") + a;
        r.fail(v, full, "not a parameter of " + name + " roadmaps (known: " + known + ")");
      }
      if (k == "resolution") {
        resolutions = integers(r, v, full, 1, 64);
      } else if (k == "vertices") {
        vertices = integers(r, v, full, 2, 10000000);
      } else if (k == "k") {
        ks = integers(r, v, full, 1, 1000);
      } else if (k == "seed" || k == "seeds") {
        if (seed_given) r.fail(v, full, "give seed or seeds, not both");
        seed_given = true;
        seeds = integers(r, v, full, 0, std::numeric_limits<long long>::max());
      }
    }
    if (kind == RoadmapKind::Grid) {
      for (const long long res : resolutions) {
        if (std::find(c.resolutions.begin(), c.resolutions.end(), int(res)) !=
            c.resolutions.end()) {
          r.fail(items[i], key, "grid resolution " + std::to_string(res) + " listed twice");
        }
        c.resolutions.push_back(int(res));
      }
      std::sort(c.resolutions.begin(), c.resolutions.end());
      continue;
    }
    const bool lattice = kind == RoadmapKind::Lattice;
    for (const long long res : lattice ? resolutions : std::vector<long long>{1}) {
      for (const long long n : lattice ? std::vector<long long>{0} : vertices) {
        for (const long long k : kind == RoadmapKind::Prm ? ks : std::vector<long long>{10}) {
          for (const long long seed : lattice ? std::vector<long long>{1} : seeds) {
            RoadmapVariant v;
            v.kind = kind;
            v.resolution = int(res);
            v.vertices = std::uint64_t(n);
            v.k = unsigned(k);
            v.seed = std::uint64_t(seed);
            v.line = lineOf(items[i]);
            for (const RoadmapVariant& other : c.roadmaps) {
              if (other.kind == v.kind && other.paramsText() == v.paramsText()) {
                r.fail(items[i], key, name + " " + v.paramsText() + " listed twice");
              }
            }
            c.roadmaps.push_back(v);
          }
        }
      }
    }
  }
}

void checkProblemRoadmaps(const SweepReader& r, const YAML::Node& root, const SweepConfig& c) {
  if (!c.resolutions.empty() && c.maps.empty()) {
    // Point at the grid entry (or at resolutions:) that has nothing to run on.
    int line = root["resolutions"] ? lineOf(root["resolutions"]) : lineOf(root);
    std::string key = "resolutions";
    const YAML::Node list = root["roadmaps"];
    for (std::size_t i = 0; !root["resolutions"] && list && list.IsSequence() && i < list.size();
         ++i) {
      if (list[i].IsMap() && list[i]["kind"] && list[i]["kind"].Scalar() == "grid") {
        line = lineOf(list[i]);
        key = "roadmaps[" + std::to_string(i) + "]";
        break;
      }
    }
    std::string why = "grid roadmaps need MovingAI maps (maps:)";
    if (!c.problems.empty()) {
      const ProblemEntry& p = c.problems.front();
      why += "; " + (p.file.empty() ? p.name : p.file) +
             (p.mesh_workspace ? " has a mesh workspace" : " has URDF robots") +
             " (problems take prm, prm_star or lattice)";
    }
    r.failAt(line, key, why);
  }
  if (!c.problems.empty() && c.roadmaps.empty()) {
    r.fail(root["problems"], "roadmaps",
           "problems need roadmaps of kind prm, prm_star or lattice (grid roadmaps are for "
           "MovingAI maps: maps:)");
  }
  for (const SolverSpec& s : c.solvers) {
    if (s.name == kAutoSolver && !c.problems.empty()) {
      r.fail(root["solvers"], "solvers",
             "auto advises on MovingAI maps only; problems take named solvers");
    }
  }
  for (const RoadmapVariant& v : c.roadmaps) {
    const std::string key = "roadmaps (" + v.kindName() + ")";
    if (c.problems.empty()) {
      r.failAt(v.line, key,
               v.kindName() +
                   " roadmaps need robot problems (problems:); MovingAI maps take "
                   "kind grid");
    }
    if (v.kind != RoadmapKind::Lattice) continue;
    for (const ProblemEntry& p : c.problems) {
      if (p.rotation) {
        r.failAt(v.line, key,
                 "lattice roadmaps are R2, but " + (p.file.empty() ? p.name : p.file) +
                     " has rotation: true");
      }
    }
  }
  if (c.resolutions.empty() && !c.maps.empty()) {
    r.fail(root["maps"], "resolutions", "required with maps (or roadmaps of kind grid)");
  }
}

}  // namespace detail
}  // namespace mrmp
