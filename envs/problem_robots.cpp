// The robot types of prm, prmstar and lattice settings: URDF bodies and their roadmaps.

#include "mrmp/envs/problem_build_detail.hpp"
#include "mrmp/geometry/swept.hpp"
#include "mrmp/error.hpp"
#include "mrmp/roadmaps/ompl_lattice_roadmap.hpp"
#include "mrmp/roadmaps/prm_roadmap.hpp"
#include "mrmp/robots/urdf_robot.hpp"

namespace mrmp::detail {
namespace {

// Validity of one robot type's configurations and motions in the workspace.
struct Validity {
  StateValidity state;
  MotionValidity motion;
};

Validity validity(const Workspace& ws, const RobotBody& body) {
  const ObstacleSet& obstacles = *ws.obstacles;
  Validity v;
  v.state = [&ws, &obstacles, &body](const double* c) {
    if (c[0] < ws.min_x || c[0] > ws.max_x || c[1] < ws.min_y || c[1] > ws.max_y) return false;
    return !obstacles.collides(body.obstacleBody(), body.pose(c));
  };
  v.motion = [&obstacles, &body](const double* a, const double* b) {
    return !sweptCollide(obstacles, body.obstacleBody(), body.pose(a), body.pose(b));
  };
  return v;
}

// The starts and goals of a type's robots, each checked against the obstacles.
std::vector<std::vector<double>> placedConfigs(const ProblemSpec& spec,
                                               const std::vector<std::size_t>& members,
                                               const StateValidity& state_valid) {
  std::vector<std::vector<double>> placed;
  for (const std::size_t i : members) {
    const AgentSpec& a = spec.agents[i];
    for (const auto* c : {&a.start, &a.goal}) {
      if (!state_valid(c->data())) {
        robotError(a, std::string(c == &a.start ? "start" : "goal") +
                          " collides with an obstacle or lies outside the workspace");
      }
      placed.push_back(*c);
    }
  }
  return placed;
}

Roadmap latticeRoadmap(const ProblemSetting& s, const Validity& v, const BuildOptions& options) {
  const RoadmapSpec& rm = s.spec.roadmap;
  const Workspace& ws = s.workspace;
  LatticeRoadmapParams lp;
  lp.termination = options.termination;
  lp.budget = options.budget;
  lp.spacing = rm.spacing;
  lp.origin_x = s.lattice_origin[0];
  lp.origin_y = s.lattice_origin[1];
  lp.points_x = int(std::floor((ws.max_x - lp.origin_x) / lp.spacing + 1e-9) + 1);
  lp.points_y = int(std::floor((ws.max_y - lp.origin_y) / lp.spacing + 1e-9) + 1);
  return buildOmplLatticeRoadmap(lp, v.state, &v.motion);
}

Roadmap prmRoadmap(const ProblemSetting& s, const Validity& v,
                   const std::vector<std::vector<double>>& required, const BuildOptions& options) {
  const RoadmapSpec& rm = s.spec.roadmap;
  const Workspace& ws = s.workspace;
  PrmParams prm;
  prm.termination = options.termination;
  prm.budget = options.budget;
  prm.star = rm.kind == RoadmapKind::PrmStar;
  prm.vertices = rm.vertices;
  prm.k = rm.k;
  prm.max_edge_length = rm.max_edge_length;
  prm.seed = rm.seed;
  EdgeTiming timing;
  timing.speed = rm.speed;
  timing.angular_speed = rm.angular_speed;
  const ConfigSpace space = s.spec.rotation ? ConfigSpace::SE2 : ConfigSpace::R2;
  const ConfigBounds cb{ws.min_x, ws.max_x, ws.min_y, ws.max_y};
  try {
    return buildPrmRoadmapWith(space, cb, v.state, v.motion, prm, timing, required);
  } catch (const BudgetError&) {
    throw;
  } catch (const ParseError&) {
    throw;
  } catch (const InputError& e) {
    // What the file's checks let through, e.g. fewer vertices than the type's starts and goals.
    specError(s.spec, rm.lines.vertices > 0 ? rm.lines.vertices : rm.lines.roadmap, e.what());
  }
}

// Every start and goal of a lattice type is a lattice point of its roadmap.
void checkLatticePoints(const ProblemSetting& s, const RobotType& t,
                        const std::vector<std::size_t>& members) {
  for (const std::size_t i : members) {
    const AgentSpec& a = s.spec.agents[i];
    for (const auto* c : {&a.start, &a.goal}) {
      if (latticeVertexOf(s, *t.roadmap, *c) == kNoVertex) {
        robotError(
            a, std::string(c == &a.start ? "start" : "goal") + " is not a vertex of the lattice");
      }
    }
  }
}

}  // namespace

void buildRobotTypes(ProblemSetting& s, const std::vector<std::vector<std::size_t>>& members,
                     const BuildOptions& options) {
  const ConfigSpace space = s.spec.rotation ? ConfigSpace::SE2 : ConfigSpace::R2;
  const bool lattice = s.spec.roadmap.kind == RoadmapKind::Lattice;
  for (const auto& idx : members) {
    RobotType t;
    t.model = s.spec.agents[idx.front()].robot;
    RobotModel model = loadUrdf(t.model.urdf);
    t.body = std::make_shared<const RobotBody>(model.name, std::move(model.shapes), space,
                                               s.spec.tolerances);
    const Validity v = validity(s.workspace, *t.body);
    std::vector<std::vector<double>> required = placedConfigs(s.spec, idx, v.state);
    if (lattice) {
      t.roadmap = std::make_shared<const Roadmap>(latticeRoadmap(s, v, options));
      checkLatticePoints(s, t, idx);
    } else {
      t.roadmap = std::make_shared<const Roadmap>(prmRoadmap(s, v, required, options));
      t.placed = std::move(required);
    }
    t.component = connectedComponents(*t.roadmap, options.termination);
    s.types.push_back(std::move(t));
  }
}

}  // namespace mrmp::detail
