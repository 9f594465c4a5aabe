#include "geometry/swept.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "geometry/detail/fcl_data.hpp"

namespace mrmp {
namespace {

// Distances are requested to 1e-9 (GJK over-estimates by at most that much); the slack is
// subtracted so the bound stays conservative. It must stay well below the tolerance by which
// robot bodies are shrunk, or touching robots could never be proven apart.
constexpr double kDistanceSlack = 1e-8;

// Advancement steps per pair of parts before giving up (and reporting a collision, which is
// conservative). Translations advance along the separating direction in a few steps; the cap only
// bites for rotating bodies that stay in near-contact for the whole motion.
constexpr int kMaxSteps = 4096;

bool convex(const Shape& s) { return s.kind != ShapeKind::Mesh; }

// Linear motion of one body over the unit interval.
struct Motion {
  Pose2 p0, p1;
  double radius;  // planar radius of the body about its origin
  Pose2 at(double s) const { return interpolate(p0, p1, s); }
  double dx() const { return p1.x - p0.x; }
  double dy() const { return p1.y - p0.y; }
  double spin() const { return radius * yawChange(p0, p1); }
};

// Conservative advancement (Mirtich 1996; Zhang et al. 2006) of one pair of parts.
// From time s, with distance d and nearest points pa, pb, the gap along n = (pb - pa) / d
// shrinks no faster than max(0, -n . (vb - va)) plus the rotational speeds (parts are convex, so
// the plane through the nearest points separates them); for a non-convex part the full relative
// speed is used instead. The pair is free until the gap can have closed; advance and repeat.
bool pairCollides(const detail::FclPart& x, bool x_convex, const Motion& a,
                  const detail::FclPart& y, bool y_convex, const Motion& b, double min_step) {
  const double wx = b.dx() - a.dx(), wy = b.dy() - a.dy();
  const double spin = a.spin() + b.spin();
  const double full_rate = std::hypot(wx, wy) + spin;
  double s = 0.0;
  for (int steps = 0;; ++steps) {
    if (steps == kMaxSteps) return true;
    const fcl::Transform3d ta = a.at(s).isometry();
    const fcl::Transform3d tb = b.at(s).isometry();
    if (detail::partsCollide(x, ta, y, tb)) return true;
    fcl::DistanceRequestd request(true);
    request.distance_tolerance = 1e-9;
    fcl::DistanceResultd result;
    const double d = fcl::distance(x.geometry.get(), ta * x.origin, y.geometry.get(), tb * y.origin,
                                   request, result);
    if (d <= 0.0) return true;
    double rate = full_rate;
    if (x_convex && y_convex) {
      const Eigen::Vector3d n = result.nearest_points[1] - result.nearest_points[0];
      const double len = std::hypot(n.x(), n.y());
      // The planar part of the separating direction; a vertical one says nothing here.
      if (len > 0.5 * n.norm() && len > 0.0) {
        const double approach = -(n.x() * wx + n.y() * wy) / len;
        rate = std::max(0.0, approach) + spin;
      }
    }
    if (rate <= 0.0) return false;
    const double step = (d - kDistanceSlack) / rate;
    if (step < min_step) return true;  // cannot be proven apart: conservative
    s += step;
    if (s >= 1.0) return false;
  }
}

}  // namespace

double sweepLength(const RigidBody& body, const Pose2& p0, const Pose2& p1) {
  return std::hypot(p1.x - p0.x, p1.y - p0.y) + body.planarRadius() * yawChange(p0, p1);
}

bool sweptCollide(const RigidBody& a, const Pose2& pa0, const Pose2& pa1, const RigidBody& b,
                  const Pose2& pb0, const Pose2& pb1, double min_interval) {
  // Most colliding motions already collide at one of a few instants: cheaper than advancing.
  for (double s : {0.0, 1.0, 0.5, 0.25, 0.75}) {
    if (collide(a, interpolate(pa0, pa1, s), b, interpolate(pb0, pb1, s))) return true;
  }
  const Motion ma{pa0, pa1, a.planarRadius()};
  const Motion mb{pb0, pb1, b.planarRadius()};
  const auto& xs = a.data().parts;
  const auto& ys = b.data().parts;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    for (std::size_t j = 0; j < ys.size(); ++j) {
      if (pairCollides(xs[i], convex(a.shapes()[i]), ma, ys[j], convex(b.shapes()[j]), mb,
                       min_interval)) {
        return true;
      }
    }
  }
  return false;
}

bool sweptCollide(const ObstacleSet& obstacles, const RigidBody& body, const Pose2& p0,
                  const Pose2& p1, double min_interval) {
  // Obstacles are many and of any shape: advance with the full speed bound on the clearance.
  const double rate = sweepLength(body, p0, p1);
  double s = 0.0;
  for (int steps = 0;; ++steps) {
    if (steps == kMaxSteps) return true;
    const Pose2 p = interpolate(p0, p1, s);
    if (obstacles.collides(body, p)) return true;
    if (rate <= 0.0) return false;
    const double d = obstacles.distance(body, p);
    if (d <= 0.0) return true;
    const double step = (d - kDistanceSlack) / rate;
    if (step < min_interval) return true;
    s += step;
    if (s >= 1.0) return false;
  }
}

}  // namespace mrmp
