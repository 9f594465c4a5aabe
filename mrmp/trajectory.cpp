#include "mrmp/trajectory.hpp"

#include <algorithm>

namespace mrmp {
namespace {

// The configuration at `frac` of the unit interval that starts at place p.
void placeConfig(const Roadmap& r, const Place& p, double frac, double* out) {
  if (p.atVertex()) {
    std::copy(r.config(p.vertex), r.config(p.vertex) + r.dimension(), out);
    return;
  }
  r.interpolate(p.edge, (p.step + frac) / r.duration(p.edge), out);
}

}  // namespace

std::vector<Trajectory> sampleTrajectories(const Instance& instance, const Solution& solution,
                                           Timestep horizon) {
  const auto n = static_cast<AgentId>(std::min(instance.size(), solution.size()));
  std::vector<Trajectory> traj(n);
  std::vector<Place> states, motions;
  for (AgentId a = 0; a < n; ++a) {
    const Roadmap& r = instance.roadmap(a);
    expandPath(r, solution[a], horizon, states, motions);
    Trajectory& tr = traj[a];
    tr.dim = r.dimension();
    tr.at.resize(std::size_t(horizon + 1) * tr.dim);
    tr.mid.resize(tr.at.size());
    tr.next.resize(tr.at.size());
    for (Timestep t = 0; t <= horizon; ++t) {
      placeConfig(r, states[t], 0.0, &tr.at[std::size_t(t) * tr.dim]);
      placeConfig(r, motions[t], 0.5, &tr.mid[std::size_t(t) * tr.dim]);
      placeConfig(r, motions[t], 1.0, &tr.next[std::size_t(t) * tr.dim]);
    }
  }
  return traj;
}

}  // namespace mrmp
