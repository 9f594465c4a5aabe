#include "mrmp/viz/footprint.hpp"

#include <cmath>
#include <vector>

#include "mrmp/viz/convex_hull.hpp"

namespace mrmp::viz {
namespace {

constexpr int kCircleSides = 48;

// A circle of `radius` in the z = z plane of `pose`, as a polygon around it.
void addCircle(const Eigen::Isometry3d& pose, double radius, double z, std::vector<Point>& out) {
  constexpr double kPi = 3.14159265358979323846;
  const double r = radius / std::cos(kPi / kCircleSides);  // the polygon contains the circle
  for (int i = 0; i < kCircleSides; ++i) {
    const double a = 2.0 * kPi * i / kCircleSides;
    const Eigen::Vector3d p = pose * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), z);
    out.push_back({p.x(), p.y()});
  }
}

void addShape(const Shape& shape, std::vector<Point>& out) {
  const Eigen::Isometry3d& o = shape.origin;
  switch (shape.kind) {
    case ShapeKind::Box:
      for (int i = 0; i < 8; ++i) {
        const Eigen::Vector3d c((i & 1 ? 0.5 : -0.5) * shape.size.x(),
                                (i & 2 ? 0.5 : -0.5) * shape.size.y(),
                                (i & 4 ? 0.5 : -0.5) * shape.size.z());
        const Eigen::Vector3d p = o * c;
        out.push_back({p.x(), p.y()});
      }
      break;
    case ShapeKind::Sphere:
      addCircle(Eigen::Isometry3d(Eigen::Translation3d(o.translation())), shape.size.x(), 0.0, out);
      break;
    case ShapeKind::Cylinder:
      addCircle(o, shape.size.x(), -shape.size.y() / 2, out);
      addCircle(o, shape.size.x(), shape.size.y() / 2, out);
      break;
    case ShapeKind::Mesh:
      if (shape.mesh) {
        for (const Eigen::Vector3d& v : shape.mesh->vertices) {
          const Eigen::Vector3d p = o * v.cwiseProduct(shape.size);
          out.push_back({p.x(), p.y()});
        }
      }
      break;
  }
}

}  // namespace

Footprint footprintOf(const RobotBody& body, const Frame& frame) {
  std::vector<Point> points;
  for (const Shape& s : body.shapes()) addShape(s, points);
  Footprint f;
  f.name = body.name();
  f.outline = convexHull(std::move(points));
  for (Point& p : f.outline) {
    if (frame.y_up) p.y = -p.y;
    f.radius = std::max(f.radius, std::hypot(p.x, p.y));
  }
  return f;
}

}  // namespace mrmp::viz
