#include "mrmp/viz/scene.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace mrmp::viz {

Pose poseAt(const Scene& scene, const AgentTrack& agent, double t) {
  const std::vector<Keyframe>& k = agent.keys;
  if (k.empty()) return {};
  if (t <= k.front().time) return scene.configs[k.front().config];
  if (t >= k.back().time) return scene.configs[k.back().config];
  // First keyframe later than t; the one before it is at or before t.
  const auto it = std::upper_bound(k.begin(), k.end(), t,
                                   [](double time, const Keyframe& f) { return time < f.time; });
  const Keyframe& b = *it;
  const Keyframe& a = *(it - 1);
  const double s = (t - a.time) / double(b.time - a.time);
  const Pose& pa = scene.configs[a.config];
  const Pose& pb = scene.configs[b.config];
  constexpr double kTwoPi = 6.28318530717958647692;
  const double dyaw = std::remainder(pb.yaw - pa.yaw, kTwoPi);
  return {pa.x + s * (pb.x - pa.x), pa.y + s * (pb.y - pa.y),
          std::remainder(pa.yaw + s * dyaw, kTwoPi)};
}

std::string describe(const Scene& scene, const ConflictEpisode& c) {
  std::ostringstream s;
  auto name = [&](AgentId a) {
    return a < scene.agents.size() ? scene.agents[a].name : "agent " + std::to_string(a);
  };
  s << name(c.a) << " and " << name(c.b) << " collide ";
  if (c.t0 == c.t1) {
    s << "at time " << c.t0;
  } else {
    s << "between times " << c.t0 << " and " << c.t1;
  }
  const Point w = scene.frame.unmap(c.where);
  s << " at (" << std::round(w.x * 1000) / 1000 << ", " << std::round(w.y * 1000) / 1000 << ")";
  return s.str();
}

}  // namespace mrmp::viz
