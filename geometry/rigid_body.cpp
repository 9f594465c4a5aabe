#include "mrmp/geometry/rigid_body.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "mrmp/geometry/detail/fcl_data.hpp"

namespace mrmp {
namespace detail {

std::shared_ptr<fcl::CollisionGeometryd> makeFclGeometry(const Shape& shape, double offset) {
  // Non-finite or huge values make FCL's bounding volumes NaN or inf (Eigen's "too many
  // iterations in Jacobi transform" on stderr), after which the shape is never hit.
  checkShape(shape);
  if (!std::isfinite(offset)) throw std::invalid_argument("collision offset is not finite");
  switch (shape.kind) {
    case ShapeKind::Box: {
      const Eigen::Vector3d s = shape.size + Eigen::Vector3d::Constant(2 * offset);
      if (s.minCoeff() <= 0) throw std::invalid_argument("box vanishes under the offset");
      return std::make_shared<fcl::Boxd>(s.x(), s.y(), s.z());
    }
    case ShapeKind::Sphere: {
      const double r = shape.size.x() + offset;
      if (r <= 0) throw std::invalid_argument("sphere vanishes under the offset");
      return std::make_shared<fcl::Sphered>(r);
    }
    case ShapeKind::Cylinder: {
      const double r = shape.size.x() + offset;
      const double l = shape.size.y() + 2 * offset;
      if (r <= 0 || l <= 0) throw std::invalid_argument("cylinder vanishes under the offset");
      return std::make_shared<fcl::Cylinderd>(r, l);
    }
    case ShapeKind::Mesh: {
      auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
      std::vector<fcl::Vector3d> points;
      points.reserve(shape.mesh->vertices.size());
      for (const auto& v : shape.mesh->vertices) points.push_back(v.cwiseProduct(shape.size));
      std::vector<fcl::Triangle> tris;
      tris.reserve(shape.mesh->triangles.size());
      for (const auto& t : shape.mesh->triangles) tris.emplace_back(t[0], t[1], t[2]);
      // FCL reports misuse by return code (and a message on stderr); none is expected here.
      if (model->beginModel(static_cast<int>(tris.size()), static_cast<int>(points.size())) !=
              fcl::BVH_OK ||
          model->addSubModel(points, tris) != fcl::BVH_OK || model->endModel() != fcl::BVH_OK) {
        throw std::invalid_argument("FCL could not build the mesh's bounding volume hierarchy");
      }
      model->computeLocalAABB();
      return model;
    }
  }
  throw std::invalid_argument("unknown shape kind");
}

bool partsCollide(const FclPart& a, const fcl::Transform3d& ta, const FclPart& b,
                  const fcl::Transform3d& tb) {
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(a.geometry.get(), ta * a.origin, b.geometry.get(), tb * b.origin, request, result);
  return result.isCollision();
}

double partsDistance(const FclPart& a, const fcl::Transform3d& ta, const FclPart& b,
                     const fcl::Transform3d& tb) {
  fcl::DistanceRequestd request;
  request.distance_tolerance = 1e-9;
  fcl::DistanceResultd result;
  const double d = fcl::distance(a.geometry.get(), ta * a.origin, b.geometry.get(), tb * b.origin,
                                 request, result);
  return std::max(0.0, d);
}

}  // namespace detail

RigidBody::RigidBody(std::vector<Shape> shapes, double offset)
    : data_(std::make_unique<detail::RigidBodyData>()) {
  if (shapes.empty()) throw std::invalid_argument("a rigid body needs at least one shape");
  data_->offset = offset;
  for (const Shape& s : shapes) {
    detail::FclPart part;
    part.geometry = detail::makeFclGeometry(s, s.kind == ShapeKind::Mesh ? 0.0 : offset);
    part.origin = s.origin;
    data_->parts.push_back(std::move(part));
    const double grow =
        s.kind == ShapeKind::Mesh ? 0.0 : std::max(0.0, offset) * 1.7320508075688772;
    data_->planar_radius = std::max(data_->planar_radius, mrmp::planarRadius(s) + grow);
  }
  data_->shapes = std::move(shapes);
}

RigidBody::~RigidBody() = default;
RigidBody::RigidBody(RigidBody&&) noexcept = default;
RigidBody& RigidBody::operator=(RigidBody&&) noexcept = default;

const std::vector<Shape>& RigidBody::shapes() const noexcept { return data_->shapes; }
double RigidBody::offset() const noexcept { return data_->offset; }
double RigidBody::planarRadius() const noexcept { return data_->planar_radius; }

bool collide(const RigidBody& a, const Pose2& pa, const RigidBody& b, const Pose2& pb) {
  const fcl::Transform3d ta = pa.isometry();
  const fcl::Transform3d tb = pb.isometry();
  for (const auto& x : a.data().parts) {
    for (const auto& y : b.data().parts) {
      if (detail::partsCollide(x, ta, y, tb)) return true;
    }
  }
  return false;
}

double distance(const RigidBody& a, const Pose2& pa, const RigidBody& b, const Pose2& pb) {
  const fcl::Transform3d ta = pa.isometry();
  const fcl::Transform3d tb = pb.isometry();
  double best = std::numeric_limits<double>::infinity();
  for (const auto& x : a.data().parts) {
    for (const auto& y : b.data().parts) {
      if (detail::partsCollide(x, ta, y, tb)) return 0.0;
      best = std::min(best, detail::partsDistance(x, ta, y, tb));
    }
  }
  return best;
}

}  // namespace mrmp
