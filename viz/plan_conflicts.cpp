#include "mrmp/viz/plan_conflicts.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include "mrmp/trajectory.hpp"

namespace mrmp::viz {
namespace {

// Pairs of agents whose x intervals [lo, hi] overlap (sort and sweep).
template <typename Visit>
void sweepPairs(const std::vector<double>& lo, const std::vector<double>& hi,
                std::vector<AgentId>& order, Visit visit) {
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](AgentId a, AgentId b) { return lo[a] < lo[b]; });
  for (std::size_t i = 0; i < order.size(); ++i) {
    for (std::size_t j = i + 1; j < order.size() && lo[order[j]] <= hi[order[i]]; ++j) {
      const AgentId a = std::min(order[i], order[j]);
      const AgentId b = std::max(order[i], order[j]);
      visit(a, b);
    }
  }
}

class EpisodeCollector {
 public:
  EpisodeCollector(const Frame& frame, std::size_t max) : frame_(frame), max_(max) {}

  // Agents a < b collide over [t0, t1], first at world points p and q.
  void add(AgentId a, AgentId b, ConflictKind kind, double t0, double t1, const double* p,
           const double* q) {
    const std::uint64_t key = (std::uint64_t(a) << 32) | b;
    const auto it = last_.find(key);
    if (it != last_.end() && list_.episodes[it->second].t1 >= t0) {
      ConflictEpisode& e = list_.episodes[it->second];
      e.t1 = std::max(e.t1, t1);
      return;
    }
    if (list_.episodes.size() >= max_) {
      list_.truncated = true;
      return;
    }
    ConflictEpisode e;
    e.a = a;
    e.b = b;
    e.first_kind = kind;
    e.t0 = t0;
    e.t1 = t1;
    e.where = frame_.map((p[0] + q[0]) / 2, (p[1] + q[1]) / 2);
    last_[key] = list_.episodes.size();
    list_.episodes.push_back(e);
  }

  bool full() const { return list_.truncated; }

  ConflictList take() {
    std::stable_sort(list_.episodes.begin(), list_.episodes.end(),
                     [](const ConflictEpisode& x, const ConflictEpisode& y) {
                       if (x.t0 != y.t0) return x.t0 < y.t0;
                       if (x.a != y.a) return x.a < y.a;
                       return x.b < y.b;
                     });
    return std::move(list_);
  }

 private:
  Frame frame_;
  std::size_t max_;
  ConflictList list_;
  std::unordered_map<std::uint64_t, std::size_t> last_;  // pair -> its latest episode
};

}  // namespace

ConflictList listConflicts(const Instance& instance, const Solution& solution,
                           const GeometricModel& geometry, EdgeCheck edge_check, const Frame& frame,
                           std::size_t max_episodes) {
  const auto n = static_cast<AgentId>(std::min(instance.size(), solution.size()));
  Timestep horizon = 0;
  for (AgentId a = 0; a < n; ++a) horizon = std::max(horizon, endTime(solution[a]));
  const std::vector<Trajectory> traj = sampleTrajectories(instance, solution, horizon);
  std::vector<double> radius(n);
  for (AgentId a = 0; a < n; ++a) radius[a] = geometry.boundingRadius(a);
  auto near = [&](const double* p, const double* q, double reach) {
    const double dx = p[0] - q[0], dy = p[1] - q[1];
    return dx * dx + dy * dy <= reach * reach;
  };

  EpisodeCollector out(frame, max_episodes);
  std::vector<double> lo(n), hi(n);
  std::vector<AgentId> order(n);
  for (Timestep t = 0; t <= horizon && !out.full(); ++t) {
    for (AgentId a = 0; a < n; ++a) {
      lo[a] = traj[a].state(t)[0] - radius[a];
      hi[a] = traj[a].state(t)[0] + radius[a];
    }
    sweepPairs(lo, hi, order, [&](AgentId a, AgentId b) {
      const double* ca = traj[a].state(t);
      const double* cb = traj[b].state(t);
      if (near(ca, cb, radius[a] + radius[b]) && geometry.overlap(a, ca, b, cb)) {
        out.add(a, b, ConflictKind::Vertex, t, t, ca, cb);
      }
    });
    if (t == horizon) break;
    const bool midpoint = edge_check == EdgeCheck::Midpoint;
    for (AgentId a = 0; a < n; ++a) {
      const double* p = midpoint ? traj[a].middle(t) : traj[a].state(t);
      const double* q = midpoint ? p : traj[a].end(t);
      lo[a] = std::min(p[0], q[0]) - radius[a];
      hi[a] = std::max(p[0], q[0]) + radius[a];
    }
    sweepPairs(lo, hi, order, [&](AgentId a, AgentId b) {
      const double reach = radius[a] + radius[b];
      if (midpoint) {
        const double* ma = traj[a].middle(t);
        const double* mb = traj[b].middle(t);
        if (near(ma, mb, reach) && geometry.overlap(a, ma, b, mb)) {
          out.add(a, b, ConflictKind::Motion, t, t + 1, ma, mb);
        }
        return;
      }
      const double* ca = traj[a].state(t);
      const double* cb = traj[b].state(t);
      const double* ea = traj[a].end(t);
      const double* eb = traj[b].end(t);
      const double la = std::hypot(ea[0] - ca[0], ea[1] - ca[1]);
      const double lb = std::hypot(eb[0] - cb[0], eb[1] - cb[1]);
      if (near(ca, cb, reach + la + lb) && geometry.motionsOverlap(a, ca, ea, b, cb, eb)) {
        const double* ma = traj[a].middle(t);
        const double* mb = traj[b].middle(t);
        out.add(a, b, ConflictKind::Motion, t, t + 1, ma, mb);
      }
    });
  }
  return out.take();
}

}  // namespace mrmp::viz
