#include "geometry/swept.hpp"

#include <cmath>
#include <functional>

namespace mrmp {
namespace {

// GJK distances are accurate to about this much; subtracted so the bound stays conservative.
constexpr double kDistanceSlack = 2e-6;

// Interval [s0, s1] of the motion is free when the clearance at its middle exceeds the largest
// relative displacement from the middle to either end; otherwise it is split in two.
bool intervalCollides(const std::function<double(double)>& clearance, double speed, double s0,
                      double s1, double min_interval) {
  struct Span {
    double s0, s1;
  };
  std::vector<Span> stack{{s0, s1}};
  while (!stack.empty()) {
    const Span span = stack.back();
    stack.pop_back();
    const double mid = 0.5 * (span.s0 + span.s1);
    const double d = clearance(mid);
    if (d <= 0.0) return true;
    const double reach = speed * 0.5 * (span.s1 - span.s0);
    if (d - kDistanceSlack > reach) continue;
    if (span.s1 - span.s0 <= min_interval) return true;  // cannot prove freedom: conservative
    stack.push_back({mid, span.s1});
    stack.push_back({span.s0, mid});
  }
  return false;
}

}  // namespace

double sweepLength(const RigidBody& body, const Pose2& p0, const Pose2& p1) {
  return std::hypot(p1.x - p0.x, p1.y - p0.y) + body.planarRadius() * yawChange(p0, p1);
}

bool sweptCollide(const RigidBody& a, const Pose2& pa0, const Pose2& pa1, const RigidBody& b,
                  const Pose2& pb0, const Pose2& pb1, double min_interval) {
  if (collide(a, pa0, b, pb0) || collide(a, pa1, b, pb1)) return true;
  const double speed = sweepLength(a, pa0, pa1) + sweepLength(b, pb0, pb1);
  auto clearance = [&](double s) {
    return distance(a, interpolate(pa0, pa1, s), b, interpolate(pb0, pb1, s));
  };
  return intervalCollides(clearance, speed, 0.0, 1.0, min_interval);
}

bool sweptCollide(const ObstacleSet& obstacles, const RigidBody& body, const Pose2& p0,
                  const Pose2& p1, double min_interval) {
  if (obstacles.collides(body, p0) || obstacles.collides(body, p1)) return true;
  const double speed = sweepLength(body, p0, p1);
  auto clearance = [&](double s) { return obstacles.distance(body, interpolate(p0, p1, s)); };
  return intervalCollides(clearance, speed, 0.0, 1.0, min_interval);
}

}  // namespace mrmp
