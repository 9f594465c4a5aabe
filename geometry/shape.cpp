#include "mrmp/geometry/shape.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace mrmp {
namespace {

std::string format(const Eigen::Vector3d& v) {
  std::ostringstream out;
  out << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return out.str();
}

std::string format(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

// Twice the area of a triangle is at most this fraction of its longest edge squared: a repeated
// corner, collinear corners, or a sliver too thin to tell from those after rounding.
constexpr double kDegenerateRatio = 1e-12;

bool degenerate(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const double longest =
      std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
  return !((b - a).cross(c - a).norm() > kDegenerateRatio * longest);
}

void checkPose(const Eigen::Isometry3d& pose) {
  if (!pose.matrix().allFinite()) throw std::invalid_argument("pose is not finite");
  const Eigen::Vector3d t = pose.translation();
  if (t.cwiseAbs().maxCoeff() > kMaxCoordinate) {
    throw std::invalid_argument("position " + format(t) + " lies beyond the coordinate bound " +
                                format(kMaxCoordinate));
  }
}

void checkSize(double value, const char* what) {
  if (!std::isfinite(value) || !(value > 0)) {
    throw std::invalid_argument(std::string(what) + " must be finite and positive, got " +
                                format(value));
  }
  if (value > kMaxCoordinate) {
    throw std::invalid_argument(std::string(what) + " " + format(value) +
                                " exceeds the size bound " + format(kMaxCoordinate));
  }
}

}  // namespace

Shape Shape::box(double sx, double sy, double sz, const Eigen::Isometry3d& origin) {
  Shape s;
  s.kind = ShapeKind::Box;
  s.size = {sx, sy, sz};
  s.origin = origin;
  checkShape(s);
  return s;
}

Shape Shape::sphere(double radius, const Eigen::Isometry3d& origin) {
  Shape s;
  s.kind = ShapeKind::Sphere;
  s.size = {radius, 0, 0};
  s.origin = origin;
  checkShape(s);
  return s;
}

Shape Shape::cylinder(double radius, double length, const Eigen::Isometry3d& origin) {
  Shape s;
  s.kind = ShapeKind::Cylinder;
  s.size = {radius, length, 0};
  s.origin = origin;
  checkShape(s);
  return s;
}

Shape Shape::meshShape(std::shared_ptr<const TriangleMesh> mesh, const Eigen::Vector3d& scale,
                       const Eigen::Isometry3d& origin) {
  Shape s;
  s.kind = ShapeKind::Mesh;
  s.size = scale;
  s.mesh = std::move(mesh);
  s.origin = origin;
  checkShape(s);
  return s;
}

void checkMesh(const TriangleMesh& mesh) {
  if (mesh.triangles.empty()) throw std::invalid_argument("mesh has no triangles");
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d& v = mesh.vertices[i];
    if (!v.allFinite()) {
      throw std::invalid_argument("vertex " + std::to_string(i + 1) +
                                  " has a non-finite coordinate " + format(v));
    }
    if (v.cwiseAbs().maxCoeff() > kMaxCoordinate) {
      throw std::invalid_argument("vertex " + std::to_string(i + 1) + " at " + format(v) +
                                  " lies beyond the coordinate bound " + format(kMaxCoordinate));
    }
  }
  const auto count = static_cast<long long>(mesh.vertices.size());
  bool any_area = false;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (int index : mesh.triangles[t]) {
      if (index < 0 || index >= count) {
        throw std::invalid_argument("triangle " + std::to_string(t + 1) + " refers to vertex " +
                                    std::to_string(static_cast<long long>(index) + 1) +
                                    ", but the mesh has " + std::to_string(count) + " vertices");
      }
    }
    const auto& [a, b, c] = mesh.triangles[t];
    if (!any_area) any_area = !degenerate(mesh.vertices[a], mesh.vertices[b], mesh.vertices[c]);
  }
  if (!any_area) {
    throw std::invalid_argument("every triangle of the mesh is degenerate (zero area)");
  }
}

void checkShape(const Shape& shape, const Eigen::Isometry3d& pose) {
  const Eigen::Isometry3d placed = pose * shape.origin;
  checkPose(placed);
  switch (shape.kind) {
    case ShapeKind::Box:
      checkSize(shape.size.x(), "box side x");
      checkSize(shape.size.y(), "box side y");
      checkSize(shape.size.z(), "box side z");
      return;
    case ShapeKind::Sphere:
      checkSize(shape.size.x(), "sphere radius");
      return;
    case ShapeKind::Cylinder:
      checkSize(shape.size.x(), "cylinder radius");
      checkSize(shape.size.y(), "cylinder length");
      return;
    case ShapeKind::Mesh: {
      if (!shape.mesh) throw std::invalid_argument("mesh shape without a mesh");
      if (!shape.size.allFinite() || (shape.size.array() == 0.0).any()) {
        throw std::invalid_argument("mesh scale " + format(shape.size) +
                                    " must be finite and non-zero");
      }
      checkMesh(*shape.mesh);
      for (std::size_t i = 0; i < shape.mesh->vertices.size(); ++i) {
        const Eigen::Vector3d p = placed * shape.mesh->vertices[i].cwiseProduct(shape.size);
        if (!p.allFinite() || p.cwiseAbs().maxCoeff() > kMaxCoordinate) {
          throw std::invalid_argument("scaled and placed, mesh vertex " + std::to_string(i + 1) +
                                      " lies at " + format(p) + ", beyond the coordinate bound " +
                                      format(kMaxCoordinate));
        }
      }
      return;
    }
  }
  throw std::invalid_argument("unknown shape kind");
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
