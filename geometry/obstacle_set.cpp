#include "mrmp/geometry/obstacle_set.hpp"

#include <algorithm>
#include <atomic>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "mrmp/geometry/detail/fcl_data.hpp"

namespace mrmp {
namespace detail {

struct ObstacleSetData {
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
  fcl::DynamicAABBTreeCollisionManagerd manager;
  std::once_flag setup_once;
  std::atomic<bool> frozen{false};
};

namespace {

struct CollideQuery {
  bool hit = false;
};

bool collideCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data) {
  auto* q = static_cast<CollideQuery*>(data);
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(o1, o2, request, result);
  if (result.isCollision()) q->hit = true;
  return q->hit;  // true stops the traversal
}

struct DistanceQuery {
  double best = std::numeric_limits<double>::infinity();
};

bool distanceCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data,
                      double& dist) {
  auto* q = static_cast<DistanceQuery*>(data);
  fcl::CollisionRequestd creq;
  fcl::CollisionResultd cres;
  fcl::collide(o1, o2, creq, cres);
  double d = 0.0;
  if (!cres.isCollision()) {
    fcl::DistanceRequestd request;
    request.distance_tolerance = 1e-9;
    fcl::DistanceResultd result;
    d = std::max(0.0, fcl::distance(o1, o2, request, result));
  }
  q->best = std::min(q->best, d);
  dist = q->best;
  return q->best <= 0.0;
}

}  // namespace
}  // namespace detail

ObstacleSet::ObstacleSet() : data_(std::make_unique<detail::ObstacleSetData>()) {}
ObstacleSet::~ObstacleSet() = default;
ObstacleSet::ObstacleSet(ObstacleSet&&) noexcept = default;
ObstacleSet& ObstacleSet::operator=(ObstacleSet&&) noexcept = default;

void ObstacleSet::add(const Shape& shape, const Eigen::Isometry3d& pose) {
  if (data_->frozen) throw std::logic_error("ObstacleSet: obstacles added after the first query");
  checkShape(shape, pose);
  auto geometry = detail::makeFclGeometry(shape, 0.0);
  auto object =
      std::make_unique<fcl::CollisionObjectd>(geometry, fcl::Transform3d(pose * shape.origin));
  object->computeAABB();
  data_->manager.registerObject(object.get());
  data_->objects.push_back(std::move(object));
}

std::size_t ObstacleSet::size() const noexcept { return data_->objects.size(); }

namespace {
void ensureSetup(detail::ObstacleSetData& d) {
  // The tree is finalised lazily on the first query; adding after querying is not supported.
  std::call_once(d.setup_once, [&] {
    d.manager.setup();
    d.frozen = true;
  });
}
}  // namespace

bool ObstacleSet::collides(const RigidBody& body, const Pose2& pose) const {
  if (data_->objects.empty()) return false;
  ensureSetup(*data_);
  const fcl::Transform3d t = pose.isometry();
  for (const auto& part : body.data().parts) {
    fcl::CollisionObjectd probe(part.geometry, t * part.origin);
    probe.computeAABB();
    detail::CollideQuery q;
    data_->manager.collide(&probe, &q, detail::collideCallback);
    if (q.hit) return true;
  }
  return false;
}

double ObstacleSet::distance(const RigidBody& body, const Pose2& pose) const {
  if (data_->objects.empty()) return std::numeric_limits<double>::infinity();
  ensureSetup(*data_);
  const fcl::Transform3d t = pose.isometry();
  double best = std::numeric_limits<double>::infinity();
  for (const auto& part : body.data().parts) {
    fcl::CollisionObjectd probe(part.geometry, t * part.origin);
    probe.computeAABB();
    detail::DistanceQuery q;
    data_->manager.distance(&probe, &q, detail::distanceCallback);
    best = std::min(best, q.best);
    if (best <= 0.0) return 0.0;
  }
  return best;
}

}  // namespace mrmp
