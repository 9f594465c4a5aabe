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

/// Largest magnitude accepted for any coordinate of collision geometry, in workspace units
/// (metres, or cells for MovingAI maps), after every scale and pose is applied: 1e6. Larger
/// values are unit or typing errors in practice (a kilometre-wide workspace is 1e3), and far
/// larger ones (1e300) overflow FCL's bounding volumes to inf or NaN, which makes the obstacle
/// silently drop out of every query. Sizes of primitives are bounded by the same value.
inline constexpr double kMaxCoordinate = 1e6;

/// A triangle mesh (vertices in metres/cells, triangles as vertex index triples).
///
/// Usable as collision geometry when checkMesh accepts it: at least one triangle, every index in
/// range, every vertex finite and within kMaxCoordinate, and at least one triangle of non-zero
/// area. Isolated degenerate triangles (zero area: a repeated index or collinear corners) are
/// accepted and kept: they are finite, FCL handles them, and in a closed surface their edges lie
/// on neighbouring triangles, so they neither hide nor add volume. A mesh whose triangles are all
/// degenerate bounds no area and is rejected: it would be an obstacle that nothing collides with.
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

  /// An axis-aligned box of full side lengths (sx, sy, sz) centred at `origin`. This and the
  /// other factories throw std::invalid_argument when checkShape rejects the result (a size
  /// that is not finite and positive, a non-finite origin, values beyond kMaxCoordinate).
  static Shape box(double sx, double sy, double sz,
                   const Eigen::Isometry3d& origin = Eigen::Isometry3d::Identity());
  /// A sphere of `radius` centred at `origin`.
  static Shape sphere(double radius,
                      const Eigen::Isometry3d& origin = Eigen::Isometry3d::Identity());
  /// A z-axis cylinder of `radius` and `length` centred at `origin`.
  static Shape cylinder(double radius, double length,
                        const Eigen::Isometry3d& origin = Eigen::Isometry3d::Identity());
  /// A mesh, scaled by `scale` (finite, non-zero factors; negative ones mirror), placed at
  /// `origin`. Throws std::invalid_argument when checkShape rejects the result.
  static Shape meshShape(std::shared_ptr<const TriangleMesh> mesh,
                         const Eigen::Vector3d& scale = Eigen::Vector3d::Ones(),
                         const Eigen::Isometry3d& origin = Eigen::Isometry3d::Identity());
};

/// Checks that `mesh` is usable as collision geometry (see TriangleMesh). Throws
/// std::invalid_argument naming the first problem; vertices and triangles are numbered from 1,
/// e.g. "vertex 3 has a non-finite coordinate (nan, 0, 0)".
void checkMesh(const TriangleMesh& mesh);

/// Checks that `shape`, placed at `pose` (composed with its origin), can be handed to FCL: a
/// finite pose whose translation is within kMaxCoordinate; primitive sizes finite, positive and
/// at most kMaxCoordinate; a mesh that passes checkMesh, with finite non-zero scale factors and
/// every scaled and placed vertex within kMaxCoordinate. Throws std::invalid_argument naming the
/// first problem.
void checkShape(const Shape& shape, const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity());

/// "box", "sphere", "cylinder" or "mesh".
const char* toString(ShapeKind kind) noexcept;

/// Largest distance in the xy-plane from the body origin's z-axis to any point of `shape`.
double planarRadius(const Shape& shape);

}  // namespace mrmp
