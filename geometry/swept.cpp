#include "mrmp/geometry/swept.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "mrmp/geometry/detail/fcl_data.hpp"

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

// Separation of two outlines beyond which FCL cannot report a collision (its tolerances are
// about 1e-6 and below).
constexpr double kSureClearance = 1e-4;

// Steps of the planar advancement before it gives up (saying nothing).
constexpr int kOutlineSteps = 256;

// Smallest step of the planar advancement, as a fraction of the motion: smaller ones mean the
// pieces approach contact, where proving them apart would take many steps.
constexpr double kOutlineMinStep = 1.0 / 1024;

using Vec2 = Eigen::Vector2d;

double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Convex hull, counter-clockwise, without repeated or collinear corners (Andrew's monotone
// chain); one corner for a point, two for a segment.
std::vector<Vec2> convexHull(std::vector<Vec2> pts) {
  std::sort(pts.begin(), pts.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return pts;
  std::vector<Vec2> hull(2 * pts.size());
  std::size_t k = 0;
  for (const Vec2& p : pts) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = pts.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  hull.resize(k - 1);
  return hull;
}

// A piece of an outline placed at a pose.
struct PlacedPiece {
  std::vector<Vec2> corners;
  double radius = 0.0;

  void place(const PlanarOutline::Piece& piece, const Pose2& p) {
    place(piece, p, std::cos(p.yaw), std::sin(p.yaw));
  }
  // With c = cos(p.yaw) and s = sin(p.yaw).
  void place(const PlanarOutline::Piece& piece, const Pose2& p, double c, double s) {
    corners.resize(piece.corners.size());
    for (std::size_t i = 0; i < corners.size(); ++i) {
      const Vec2& q = piece.corners[i];
      corners[i] = Vec2(p.x + c * q.x() - s * q.y(), p.y + s * q.x() + c * q.y());
    }
    radius = piece.radius;
  }
};

// Nearest point to p on segment [a, b].
Vec2 nearestOnSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 <= 0.0) return a;
  return a + std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) * ab;
}

bool insidePolygon(const std::vector<Vec2>& poly, const Vec2& p) {
  if (poly.size() < 3) return false;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    if (cross(poly[i], poly[(i + 1) % poly.size()], p) < 0) return false;
  }
  return true;
}

bool segmentsCross(const Vec2& p1, const Vec2& p2, const Vec2& q1, const Vec2& q2) {
  const double o1 = cross(p1, p2, q1), o2 = cross(p1, p2, q2);
  const double o3 = cross(q1, q2, p1), o4 = cross(q1, q2, p2);
  return o1 * o2 <= 0 && o3 * o4 <= 0;
}

// Distance between two convex polygons (0 when they overlap; rounding may only make it
// smaller), and the unit direction from the nearest point of a to that of b.
double polygonGap(const std::vector<Vec2>& a, const std::vector<Vec2>& b, Vec2& dir) {
  if (insidePolygon(a, b[0]) || insidePolygon(b, a[0])) return 0.0;
  const std::size_t na = a.size(), nb = b.size();
  if (na >= 2 && nb >= 2) {
    for (std::size_t i = 0; i < na; ++i) {
      for (std::size_t j = 0; j < nb; ++j) {
        if (segmentsCross(a[i], a[(i + 1) % na], b[j], b[(j + 1) % nb])) return 0.0;
      }
    }
  }
  // Disjoint convex polygons: the nearest points are a corner of one and a point on an edge
  // of the other.
  double best = std::numeric_limits<double>::infinity();
  auto take = [&](const Vec2& from, const Vec2& to) {
    const double d = (to - from).norm();
    if (d < best) {
      best = d;
      dir = (to - from) / d;
    }
  };
  for (std::size_t i = 0; i < na; ++i) {
    for (std::size_t j = 0; j < nb; ++j) {
      take(a[i], nearestOnSegment(a[i], b[j], b[(j + 1) % nb]));
      take(nearestOnSegment(b[j], a[i], a[(i + 1) % na]), b[j]);
    }
  }
  return best;
}

// Whether two pieces stay more than `clearance` apart while moving (planar conservative
// advancement: the gap along the direction between the nearest points shrinks no faster than
// the approach speed along it plus the rotational speeds).
bool piecesStayApart(const PlanarOutline::Piece& x, const Motion& a, const PlanarOutline::Piece& y,
                     const Motion& b, double clearance) {
  const double wx = b.dx() - a.dx(), wy = b.dy() - a.dy();
  const double spin = x.reach * yawChange(a.p0, a.p1) + y.reach * yawChange(b.p0, b.p1);
  thread_local PlacedPiece px, py;  // reused: no allocation per test
  double s = 0.0;
  for (int steps = 0; steps < kOutlineSteps; ++steps) {
    px.place(x, a.at(s));
    py.place(y, b.at(s));
    Vec2 dir(0, 0);
    const double d = polygonGap(px.corners, py.corners, dir) - px.radius - py.radius;
    if (!(d > clearance)) return false;
    const double rate = std::max(0.0, -(dir.x() * wx + dir.y() * wy)) + spin;
    if (rate <= 0.0) return true;
    const double step = (d - clearance) / rate;
    if (step < kOutlineMinStep) return false;  // closing in on contact: leave it to FCL
    s += step;
    if (s >= 1.0) return true;
  }
  return false;
}

// The instants at which sweptCollide tests first: most colliding motions already collide at one
// of them, which is cheaper than advancing.
constexpr std::array<double, 5> kSamples = {0.0, 1.0, 0.5, 0.25, 0.75};

// After kSamples, sweptCollide looks for a colliding instant on the odd multiples of 1/8, 1/16,
// ... up to 1/kFinestGrid before it advances.
constexpr int kFinestGrid = 64;

// Whether a and b collide at instant s (false when their outlines are surely apart there).
bool collideAt(const RigidBody& a, const PlanarOutline& oa, const Pose2& pa0, const Pose2& pa1,
               const RigidBody& b, const PlanarOutline& ob, const Pose2& pb0, const Pose2& pb1,
               double s) {
  const Pose2 pa = interpolate(pa0, pa1, s), pb = interpolate(pb0, pb1, s);
  return !surelyApart(oa, pa, ob, pb) && collide(a, pa, b, pb);
}

// The instant at which the origins of the two bodies come closest.
double closestApproach(const Pose2& pa0, const Pose2& pa1, const Pose2& pb0, const Pose2& pb1) {
  const double dx = pb0.x - pa0.x, dy = pb0.y - pa0.y;
  const double wx = (pb1.x - pb0.x) - (pa1.x - pa0.x);
  const double wy = (pb1.y - pb0.y) - (pa1.y - pa0.y);
  const double ww = wx * wx + wy * wy;
  return ww > 0 ? std::clamp(-(dx * wx + dy * wy) / ww, 0.0, 1.0) : 0.0;
}

// The advancement phase of sweptCollide, over every pair of parts.
bool partsAdvanceIntoContact(const RigidBody& a, const Pose2& pa0, const Pose2& pa1,
                             const RigidBody& b, const Pose2& pb0, const Pose2& pb1,
                             double min_interval) {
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

}  // namespace

PlanarOutline::PlanarOutline(const RigidBody& body) {
  const double grow = std::max(0.0, body.offset()) * std::sqrt(3.0);
  for (const Shape& shape : body.shapes()) {
    Piece piece;
    std::vector<Vec2> pts;
    auto take = [&](const Eigen::Vector3d& local) {
      const Eigen::Vector3d p = shape.origin * local;
      pts.emplace_back(p.x(), p.y());
    };
    switch (shape.kind) {
      case ShapeKind::Box: {
        const Eigen::Vector3d h = shape.size / 2;
        for (int i = 0; i < 8; ++i) {
          take({(i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z()});
        }
        piece.radius = grow;
        break;
      }
      case ShapeKind::Sphere:
        take(Eigen::Vector3d::Zero());
        piece.radius = shape.size.x() + grow;
        break;
      case ShapeKind::Cylinder:
        // Within the hull of its two end discs, whatever its tilt.
        take({0, 0, shape.size.y() / 2});
        take({0, 0, -shape.size.y() / 2});
        piece.radius = shape.size.x() + grow;
        break;
      case ShapeKind::Mesh:
        for (const auto& v : shape.mesh->vertices) take(v.cwiseProduct(shape.size));
        break;
    }
    piece.corners = convexHull(std::move(pts));
    for (const Vec2& c : piece.corners) piece.reach = std::max(piece.reach, c.norm());
    piece.reach += piece.radius;
    pieces_.push_back(std::move(piece));
  }
}

bool surelyApart(const PlanarOutline& oa, const Pose2& pa, const PlanarOutline& ob,
                 const Pose2& pb) {
  // Each piece placed once (reused: no allocation per test).
  thread_local PlacedPiece px;
  thread_local std::vector<PlacedPiece> pys;
  const double ca = std::cos(pa.yaw), sa = std::sin(pa.yaw);
  const double cb = std::cos(pb.yaw), sb = std::sin(pb.yaw);
  if (pys.size() < ob.pieces().size()) pys.resize(ob.pieces().size());
  for (std::size_t k = 0; k < ob.pieces().size(); ++k) pys[k].place(ob.pieces()[k], pb, cb, sb);
  for (const auto& x : oa.pieces()) {
    px.place(x, pa, ca, sa);
    for (std::size_t k = 0; k < ob.pieces().size(); ++k) {
      const PlacedPiece& py = pys[k];
      Vec2 dir;
      if (!(polygonGap(px.corners, py.corners, dir) - px.radius - py.radius > kSureClearance)) {
        return false;
      }
    }
  }
  return true;
}

bool sweptSurelyApart(const RigidBody& a, const PlanarOutline& oa, const Pose2& pa0,
                      const Pose2& pa1, const RigidBody& b, const PlanarOutline& ob,
                      const Pose2& pb0, const Pose2& pb1, double min_interval) {
  const Motion ma{pa0, pa1, a.planarRadius()};
  const Motion mb{pb0, pb1, b.planarRadius()};
  // sweptCollide advances each pair of parts by at least (distance - slack) / full_rate per step
  // and gives up below min_interval or after kMaxSteps: with this clearance neither can happen.
  const double full_rate = std::hypot(mb.dx() - ma.dx(), mb.dy() - ma.dy()) + ma.spin() + mb.spin();
  const double clearance = std::max(
      kSureClearance, 2 * kDistanceSlack + full_rate * std::max(2.0 / kMaxSteps, 2 * min_interval));
  for (const auto& x : oa.pieces()) {
    for (const auto& y : ob.pieces()) {
      if (!piecesStayApart(x, ma, y, mb, clearance)) return false;
    }
  }
  return true;
}

double sweepLength(const RigidBody& body, const Pose2& p0, const Pose2& p1) {
  return std::hypot(p1.x - p0.x, p1.y - p0.y) + body.planarRadius() * yawChange(p0, p1);
}

bool sweptCollide(const RigidBody& a, const Pose2& pa0, const Pose2& pa1, const RigidBody& b,
                  const Pose2& pb0, const Pose2& pb1, double min_interval) {
  for (double s : kSamples) {
    if (collide(a, interpolate(pa0, pa1, s), b, interpolate(pb0, pb1, s))) return true;
  }
  return partsAdvanceIntoContact(a, pa0, pa1, b, pb0, pb1, min_interval);
}

bool sweptCollide(const RigidBody& a, const PlanarOutline& oa, const Pose2& pa0, const Pose2& pa1,
                  const RigidBody& b, const PlanarOutline& ob, const Pose2& pb0, const Pose2& pb1,
                  double min_interval) {
  // Any of the instants deciding is enough, in any order: try them nearest first, skipping those
  // where the outlines are apart (collide cannot hold there).
  std::array<std::pair<double, double>, kSamples.size()> order;
  for (std::size_t k = 0; k < kSamples.size(); ++k) {
    const Pose2 pa = interpolate(pa0, pa1, kSamples[k]), pb = interpolate(pb0, pb1, kSamples[k]);
    order[k] = {std::hypot(pb.x - pa.x, pb.y - pa.y), kSamples[k]};
  }
  std::sort(order.begin(), order.end());
  for (const auto& [gap, s] : order) {
    if (collideAt(a, oa, pa0, pa1, b, ob, pb0, pb1, s)) return true;
  }
  if (sweptSurelyApart(a, oa, pa0, pa1, b, ob, pb0, pb1, min_interval)) return false;
  // The advancement cannot step over an instant at which the bodies collide (that is what makes
  // it conservative), so such an instant gives its answer: look for one where a collision is
  // likeliest (the origins' closest approach), then on finer and finer grids. An advancement
  // into contact takes hundreds of distance queries, one of these a single collision query.
  if (collideAt(a, oa, pa0, pa1, b, ob, pb0, pb1, closestApproach(pa0, pa1, pb0, pb1))) {
    return true;
  }
  for (int n = 8; n <= kFinestGrid; n *= 2) {
    for (int k = 1; k < n; k += 2) {
      if (collideAt(a, oa, pa0, pa1, b, ob, pb0, pb1, double(k) / n)) return true;
    }
  }
  return partsAdvanceIntoContact(a, pa0, pa1, b, pb0, pb1, min_interval);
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
