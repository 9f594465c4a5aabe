#include "mrmp/validate.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "mrmp/trajectory.hpp"

namespace mrmp {
namespace {

std::string at(const Instance& inst, AgentId a, Timestep t) {
  return inst.describe(a) + " at time " + std::to_string(t);
}

ValidationResult fail(std::string s) { return ValidationResult{false, std::move(s)}; }

}  // namespace

ValidationResult validateSolution(const Instance& instance, const Solution& solution,
                                  const GeometricModel& geometry,
                                  const ValidationOptions& options) {
  const auto n = static_cast<AgentId>(instance.size());
  if (solution.size() != n) {
    return fail("solution has " + std::to_string(solution.size()) + " paths for " +
                std::to_string(n) + " agents");
  }
  Timestep horizon = 0;
  for (AgentId a = 0; a < n; ++a) {
    const Path& p = solution[a];
    const Agent& ag = instance.agents[a];
    if (p.empty()) return fail(instance.describe(a) + " has an empty path");
    if (p.front().time != 0) return fail(instance.describe(a) + "'s path does not start at time 0");
    if (p.front().vertex != ag.start)
      return fail(instance.describe(a) + " does not start at its start");
    if (p.back().vertex != ag.goal) return fail(instance.describe(a) + " does not end at its goal");
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p[i].vertex >= ag.roadmap->numVertices()) {
        return fail(at(instance, a, p[i].time) + " is at an unknown vertex");
      }
      if (i == 0) continue;
      const Timestep dt = p[i].time - p[i - 1].time;
      if (p[i].vertex == p[i - 1].vertex) {
        if (dt != 1)
          return fail(at(instance, a, p[i - 1].time) + " waits " + std::to_string(dt) +
                      " timesteps in one step");
        continue;
      }
      const EdgeId e = ag.roadmap->findEdge(p[i - 1].vertex, p[i].vertex);
      if (e == kNoEdge) return fail(at(instance, a, p[i - 1].time) + " moves along a non-edge");
      if (ag.roadmap->duration(e) != dt) {
        return fail(at(instance, a, p[i - 1].time) + " traverses an edge of duration " +
                    std::to_string(ag.roadmap->duration(e)) + " in " + std::to_string(dt));
      }
    }
    horizon = std::max(horizon, endTime(p));
  }

  const std::vector<Trajectory> traj = sampleTrajectories(instance, solution, horizon);

  if (options.check_obstacles) {
    for (AgentId a = 0; a < n; ++a) {
      for (Timestep t = 0; t <= horizon; ++t) {
        if (!geometry.isFree(a, traj[a].state(t)))
          return fail(at(instance, a, t) + " collides with an obstacle");
        if (t == horizon) break;
        const bool motion_ok = options.edge_check == EdgeCheck::Midpoint
                                   ? geometry.isFree(a, traj[a].middle(t))
                                   : geometry.isMotionFree(a, traj[a].state(t), traj[a].end(t));
        if (!motion_ok) {
          return fail(at(instance, a, t) + " collides with an obstacle while moving to time " +
                      std::to_string(t + 1));
        }
      }
    }
  }

  std::vector<double> radius(n);
  for (AgentId a = 0; a < n; ++a) radius[a] = geometry.boundingRadius(a);
  auto near = [&](const double* p, const double* q, double reach) {
    const double dx = p[0] - q[0], dy = p[1] - q[1];
    return dx * dx + dy * dy <= reach * reach;
  };
  auto pair_name = [&](AgentId a, AgentId b) {
    return instance.describe(a) + " and " + instance.describe(b);
  };
  for (Timestep t = 0; t <= horizon; ++t) {
    for (AgentId a = 0; a < n; ++a) {
      for (AgentId b = a + 1; b < n; ++b) {
        const double reach = radius[a] + radius[b];
        const double* ca = traj[a].state(t);
        const double* cb = traj[b].state(t);
        if (near(ca, cb, reach) && geometry.overlap(a, ca, b, cb)) {
          return fail(pair_name(a, b) + " collide at time " + std::to_string(t));
        }
        if (t == horizon) continue;
        bool hit = false;
        if (options.edge_check == EdgeCheck::Midpoint) {
          const double* ma = traj[a].middle(t);
          const double* mb = traj[b].middle(t);
          hit = near(ma, mb, reach) && geometry.overlap(a, ma, b, mb);
        } else {
          const double* ea = traj[a].end(t);
          const double* eb = traj[b].end(t);
          const double la = std::hypot(ea[0] - ca[0], ea[1] - ca[1]);
          const double lb = std::hypot(eb[0] - cb[0], eb[1] - cb[1]);
          hit = near(ca, cb, reach + la + lb) && geometry.motionsOverlap(a, ca, ea, b, cb, eb);
        }
        if (hit) {
          return fail(pair_name(a, b) + " collide between times " + std::to_string(t) + " and " +
                      std::to_string(t + 1));
        }
      }
    }
  }
  return {};
}

}  // namespace mrmp
