#pragma once
/// \file
/// Collision shapes: primitives and triangle meshes, each with its pose in a body frame.

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace mrmp {

/// A triangle mesh (vertices in metres/cells, triangles as vertex index triples).
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
};

/// The kinds of collision geometry.
enum class ShapeKind : std::uint8_t { Box, Sphere, Cylinder, Mesh };

/// One collision element: a primitive or a mesh placed at `origin` in its body's frame.
struct Shape {
  ShapeKind kind = ShapeKind::Box;
  /// Box: full side lengths (x, y, z). Sphere: (radius, -, -). Cylinder: (radius, length, -),
  /// axis along z. Mesh: scale factors (x, y, z).
  Eigen::Vector3d size = Eigen::Vector3d::Ones();
  std::shared_ptr<const TriangleMesh> mesh;  ///< Mesh only
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();

  /// An axis-aligned box of full side lengths (sx, sy, sz) centred at `origin`.
  static Shape box(double sx, double sy, double sz,
                   const Eigen::Isometry3d& origin = Eigen::Isometry3d::Identity());
  /// A sphere of `radius` centred at `origin`.
  static Shape sphere(double radius,
                      const Eigen::Isometry3d& origin = Eigen::Isometry3d::Identity());
  /// A z-axis cylinder of `radius` and `length` centred at `origin`.
  static Shape cylinder(double radius, double length,
                        const Eigen::Isometry3d& origin = Eigen::Isometry3d::Identity());
  /// A mesh, scaled by `scale`, placed at `origin`.
  static Shape meshShape(std::shared_ptr<const TriangleMesh> mesh,
                         const Eigen::Vector3d& scale = Eigen::Vector3d::Ones(),
                         const Eigen::Isometry3d& origin = Eigen::Isometry3d::Identity());
};

/// "box", "sphere", "cylinder" or "mesh".
const char* toString(ShapeKind kind) noexcept;

/// Largest distance in the xy-plane from the body origin's z-axis to any point of `shape`.
double planarRadius(const Shape& shape);

}  // namespace mrmp
