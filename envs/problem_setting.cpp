// buildSetting: workspaces, robot bodies and roadmaps of a ProblemSpec, sizes checked first.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>

#include "mrmp/envs/movingai.hpp"
#include "mrmp/envs/problem.hpp"
#include "mrmp/envs/problem_build_detail.hpp"
#include "mrmp/geometry/swept.hpp"
#include "mrmp/error.hpp"
#include "mrmp/roadmaps/ompl_lattice_roadmap.hpp"
#include "mrmp/roadmaps/prm_roadmap.hpp"
#include "mrmp/robots/urdf_robot.hpp"

namespace mrmp {
namespace detail {

[[noreturn]] void specError(const ProblemSpec& spec, int line, const std::string& what) {
  if (spec.source.empty()) throw InputError(what);
  throw ParseError(spec.source, line, what);
}

std::string agentWhere(const AgentSpec& a) {
  if (a.source.empty()) return "";
  return a.source + (a.line > 0 ? ":" + std::to_string(a.line) : "") + ": ";
}

[[noreturn]] void robotError(const AgentSpec& a, const std::string& what) {
  throw InputError(agentWhere(a) + "robot " + a.name + ": " + what);
}

VertexId latticeVertexOf(const ProblemSetting& s, const Roadmap& roadmap,
                         const std::vector<double>& c) {
  const double fx = (c[0] - s.lattice_origin[0]) / s.spec.roadmap.spacing;
  const double fy = (c[1] - s.lattice_origin[1]) / s.spec.roadmap.spacing;
  if (std::abs(fx - std::round(fx)) >= 1e-6 || std::abs(fy - std::round(fy)) >= 1e-6) {
    return kNoVertex;
  }
  return roadmap.latticeVertex(int(std::lround(fx)), int(std::lround(fy)));
}

}  // namespace detail

using detail::robotError;
using detail::specError;

int ProblemSetting::typeOf(const RobotSpec& model) const {
  for (std::size_t i = 0; i < types.size(); ++i) {
    if (types[i].model == model) return int(i);
  }
  return -1;
}

namespace {

using Clock = std::chrono::steady_clock;

// `v` as a problem file would write it: 0.5, 1, 1e-9.
std::string numberText(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  std::string s = buf;
  const std::size_t e = s.find('e');
  if (e == std::string::npos) return s;
  std::string exp = s.substr(e + 1);
  const bool negative = exp[0] == '-';
  exp = exp.substr(exp[0] == '-' || exp[0] == '+' ? 1 : 0);
  while (exp.size() > 1 && exp[0] == '0') exp.erase(0, 1);
  return s.substr(0, e + 1) + (negative ? "-" : "") + exp;
}

// A predicted count held in a double, as an integer (saturating).
std::uint64_t toCount(double v) {
  if (!(v < 18446744073709551615.0)) return std::numeric_limits<std::uint64_t>::max();
  return v > 0 ? std::uint64_t(v) : 0;
}

[[noreturn]] void overBudget(const ProblemSpec& spec, int line, const std::string& what) {
  const std::string where =
      spec.source.empty() ? "" : spec.source + (line > 0 ? ":" + std::to_string(line) : "") + ": ";
  throw BudgetError(where + what);
}

Workspace buildWorkspace(const ProblemSpec& spec, std::shared_ptr<const GridMap>& map) {
  const WorkspaceSpec& ws = spec.workspace;
  if (ws.map || !ws.map_file.empty()) {
    if (!ws.meshes.empty()) specError(spec, ws.line, "workspace takes a map or meshes, not both");
    map = ws.map ? ws.map : std::make_shared<const GridMap>(loadMovingAiMap(ws.map_file));
    return gridWorkspace(*map);
  }
  try {
    return meshWorkspace(ws.meshes, ws.bounds);
  } catch (const ParseError&) {
    throw;  // names the mesh file and line
  } catch (const InputError& e) {
    specError(spec, ws.line, e.what());  // bad bounds, pose or scale: name the problem file
  }
}

// Robots with equal models, in the order of their models' first appearance.
std::vector<std::vector<std::size_t>> teamTypes(const ProblemSpec& spec) {
  std::vector<RobotSpec> models;
  std::vector<std::vector<std::size_t>> members;
  for (std::size_t i = 0; i < spec.agents.size(); ++i) {
    std::size_t t = 0;
    while (t < models.size() && !(models[t] == spec.agents[i].robot)) ++t;
    if (t == models.size()) {
      models.push_back(spec.agents[i].robot);
      members.emplace_back();
    }
    members[t].push_back(i);
  }
  return members;
}

void checkLatticeSize(const ProblemSpec& spec, const Workspace& ws, std::uint64_t types,
                      const std::string& per_type, const BuildBudget& budget,
                      std::array<double, 2> origin) {
  const RoadmapSpec& rm = spec.roadmap;
  const int at = rm.lines.spacing > 0 ? rm.lines.spacing : rm.lines.roadmap;
  const double nx = std::floor((ws.max_x - origin[0]) / rm.spacing + 1e-9) + 1;
  const double ny = std::floor((ws.max_y - origin[1]) / rm.spacing + 1e-9) + 1;
  if (!(nx >= 1) || !(ny >= 1)) {
    specError(spec, rm.lines.origin > 0 ? rm.lines.origin : rm.lines.roadmap,
              "roadmap.origin lies beyond the workspace bounds");
  }
  const std::uint64_t points = toCount(nx * ny * double(types));
  if (points > budget.max_vertices) {
    overBudget(spec, at,
               "roadmap.spacing " + numberText(rm.spacing) + per_type + " gives " +
                   aboutCount(points) + " lattice points, over the budget of " +
                   groupThousands(budget.max_vertices));
  }
  if (nx >= double(std::numeric_limits<int>::max()) ||
      ny >= double(std::numeric_limits<int>::max())) {
    specError(spec, at, "roadmap.spacing gives too many lattice points along an axis");
  }
}

void checkPrmSize(const ProblemSpec& spec, std::uint64_t types, const std::string& per_type,
                  const BuildBudget& budget) {
  const RoadmapSpec& rm = spec.roadmap;
  const int at = rm.lines.vertices > 0 ? rm.lines.vertices : rm.lines.roadmap;
  const std::uint64_t vertices = saturatingMultiply(rm.vertices, types);
  if (vertices > budget.max_vertices) {
    overBudget(spec, at,
               "roadmap.vertices " + groupThousands(rm.vertices) +
                   (types > 1 ? per_type + " is " + groupThousands(vertices) +
                                    " roadmap vertices, over the budget of " +
                                    groupThousands(budget.max_vertices)
                              : " is over the budget of " + groupThousands(budget.max_vertices) +
                                    " roadmap vertices"));
  }
  // Each new vertex tries k neighbours; PRM* takes k = ceil(e (1 + 1/d) log n).
  const bool star = rm.kind == RoadmapKind::PrmStar;
  const double e_const = 2.718281828459045 * (1.0 + 1.0 / (spec.rotation ? 3.0 : 2.0));
  const std::uint64_t k =
      star ? std::uint64_t(std::ceil(e_const * std::log(double(rm.vertices)))) : rm.k;
  const std::uint64_t edges = saturatingMultiply(vertices, k);
  if (edges > budget.max_edges) {
    overBudget(spec, star || rm.lines.k == 0 ? at : rm.lines.k,
               "roadmap.vertices " + groupThousands(rm.vertices) + " with k " + std::to_string(k) +
                   per_type + " give " + aboutCount(edges) + " roadmap edges, over the budget of " +
                   groupThousands(budget.max_edges));
  }
}

// Sizes against the budget, before anything is built (counted in doubles: no wrapping).
void checkRobotSizes(const ProblemSpec& spec, const Workspace& ws, std::uint64_t types,
                     const BuildBudget& budget, std::array<double, 2> origin) {
  const std::string per_type =
      types > 1 ? " for " + std::to_string(types) + " robot types (one roadmap each)" : "";
  if (spec.roadmap.kind == RoadmapKind::Lattice) {
    checkLatticeSize(spec, ws, types, per_type, budget, origin);
  } else {
    checkPrmSize(spec, types, per_type, budget);
  }
}

void checkModels(const ProblemSpec& spec) {
  const bool grid = spec.roadmap.kind == RoadmapKind::Grid;
  for (const AgentSpec& a : spec.agents) {
    const std::string who = a.name.empty() ? "an agent" : "robot " + a.name;
    if (grid && (!a.robot.urdf.empty() || a.robot.footprint != spec.roadmap.footprint)) {
      throw InputError(detail::agentWhere(a) + who +
                       ": grid roadmaps take square robots of the roadmap's footprint");
    }
    if (!grid && a.robot.urdf.empty()) {
      throw InputError(detail::agentWhere(a) + who + ": " + toString(spec.roadmap.kind) +
                       " roadmaps take URDF robots");
    }
    const std::size_t dim = !grid && spec.rotation ? 3 : 2;
    if (a.start.size() != dim || a.goal.size() != dim) {
      throw InputError(detail::agentWhere(a) + who + ": start and goal need " +
                       std::to_string(dim) + " coordinates");
    }
  }
  if (spec.roadmap.kind == RoadmapKind::Lattice && spec.rotation) {
    specError(spec, spec.roadmap.lines.roadmap, "lattice roadmaps are R2: set rotation: false");
  }
}

Representation describe(const ProblemSpec& spec) {
  const RoadmapSpec& rm = spec.roadmap;
  Representation r;
  r.kind = rm.kind;
  auto add = [&r](const std::string& k, const std::string& v) { r.params.emplace_back(k, v); };
  switch (rm.kind) {
    case RoadmapKind::Grid:
      add("resolution", std::to_string(rm.resolution));
      add("footprint", numberText(rm.footprint));
      return r;
    case RoadmapKind::Prm:
    case RoadmapKind::PrmStar:
      add("vertices", std::to_string(rm.vertices));
      if (rm.kind == RoadmapKind::Prm) add("k", std::to_string(rm.k));
      add("max_edge_length", numberText(rm.max_edge_length));
      add("seed", std::to_string(rm.seed));
      break;
    case RoadmapKind::Lattice:
      add("spacing", numberText(rm.spacing));
      break;
  }
  add("speed", numberText(rm.speed));
  if (spec.rotation) add("angular_speed", numberText(rm.angular_speed));
  return r;
}

void buildGrid(ProblemSetting& s, const BuildOptions& options) {
  const RoadmapSpec& rm = s.spec.roadmap;
  if (!s.map) specError(s.spec, s.spec.workspace.line, "grid roadmaps need a MovingAI map");
  HybridGridParams params;
  params.resolution = rm.resolution;
  params.footprint = rm.footprint;
  params.budget = options.budget;
  params.termination = options.termination;
  try {
    s.grid = buildHybridGridRoadmap(*s.map, params);
  } catch (const BudgetError& e) {
    const std::string& file = s.spec.workspace.map_file;
    throw BudgetError(file.empty() ? std::string(e.what()) : file + ": " + e.what());
  }
  RobotType t;
  t.model.footprint = rm.footprint;
  t.body = std::make_shared<const RobotBody>(RobotBody::square(rm.footprint, s.spec.tolerances));
  t.roadmap = s.grid->roadmap;
  t.component = connectedComponents(*t.roadmap, options.termination);
  s.types.push_back(std::move(t));
  s.cost_unit = rm.resolution;
}

}  // namespace

std::shared_ptr<const ProblemSetting> buildSetting(const ProblemSpec& spec,
                                                   const BuildOptions& options) {
  const auto t0 = Clock::now();
  checkModels(spec);
  auto s = std::make_shared<ProblemSetting>();
  s->spec = spec;
  s->workspace = buildWorkspace(spec, s->map);
  s->representation = describe(spec);
  if (spec.roadmap.kind == RoadmapKind::Grid) {
    buildGrid(*s, options);
  } else {
    const auto members = teamTypes(spec);
    const Workspace& ws = s->workspace;
    s->lattice_origin = spec.roadmap.origin.value_or(std::array<double, 2>{ws.min_x, ws.min_y});
    checkRobotSizes(spec, ws, members.size(), options.budget, s->lattice_origin);
    detail::buildRobotTypes(*s, members, options);
  }
  for (const RobotType& t : s->types) {
    s->representation.vertices += t.roadmap->numVertices();
    s->representation.edges += t.roadmap->numEdges();
  }
  s->representation.roadmap_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return s;
}

}  // namespace mrmp
