#include "geometry/shape.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mrmp {

Shape Shape::box(double sx, double sy, double sz, const Eigen::Isometry3d& origin) {
  if (!(sx > 0 && sy > 0 && sz > 0)) throw std::invalid_argument("box sides must be positive");
  Shape s;
  s.kind = ShapeKind::Box;
  s.size = {sx, sy, sz};
  s.origin = origin;
  return s;
}

Shape Shape::sphere(double radius, const Eigen::Isometry3d& origin) {
  if (!(radius > 0)) throw std::invalid_argument("sphere radius must be positive");
  Shape s;
  s.kind = ShapeKind::Sphere;
  s.size = {radius, 0, 0};
  s.origin = origin;
  return s;
}

Shape Shape::cylinder(double radius, double length, const Eigen::Isometry3d& origin) {
  if (!(radius > 0 && length > 0)) throw std::invalid_argument("cylinder sizes must be positive");
  Shape s;
  s.kind = ShapeKind::Cylinder;
  s.size = {radius, length, 0};
  s.origin = origin;
  return s;
}

Shape Shape::meshShape(std::shared_ptr<const TriangleMesh> mesh, const Eigen::Vector3d& scale,
                       const Eigen::Isometry3d& origin) {
  if (!mesh || mesh->triangles.empty()) throw std::invalid_argument("mesh has no triangles");
  Shape s;
  s.kind = ShapeKind::Mesh;
  s.size = scale;
  s.mesh = std::move(mesh);
  s.origin = origin;
  return s;
}

const char* toString(ShapeKind kind) noexcept {
  switch (kind) {
    case ShapeKind::Box:
      return "box";
    case ShapeKind::Sphere:
      return "sphere";
    case ShapeKind::Cylinder:
      return "cylinder";
    case ShapeKind::Mesh:
      return "mesh";
  }
  return "unknown";
}

double planarRadius(const Shape& shape) {
  double r = 0.0;
  auto take = [&](const Eigen::Vector3d& local) {
    const Eigen::Vector3d p = shape.origin * local;
    r = std::max(r, std::hypot(p.x(), p.y()));
  };
  switch (shape.kind) {
    case ShapeKind::Box: {
      const Eigen::Vector3d h = shape.size / 2;
      for (int i = 0; i < 8; ++i) {
        take({(i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z()});
      }
      break;
    }
    case ShapeKind::Sphere: {
      const Eigen::Vector3d c = shape.origin.translation();
      r = std::hypot(c.x(), c.y()) + shape.size.x();
      break;
    }
    case ShapeKind::Cylinder: {
      // Bound by the cylinder's enclosing sphere.
      const Eigen::Vector3d c = shape.origin.translation();
      r = std::hypot(c.x(), c.y()) + std::hypot(shape.size.x(), shape.size.y() / 2);
      break;
    }
    case ShapeKind::Mesh:
      for (const auto& v : shape.mesh->vertices) take(v.cwiseProduct(shape.size));
      break;
  }
  return r;
}

}  // namespace mrmp
