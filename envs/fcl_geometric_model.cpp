#include "mrmp/envs/fcl_geometric_model.hpp"

#include <stdexcept>

#include "mrmp/geometry/swept.hpp"

namespace mrmp {

FclGeometricModel::FclGeometricModel(Workspace workspace,
                                     std::vector<std::shared_ptr<const RobotBody>> bodies)
    : workspace_(std::move(workspace)), bodies_(std::move(bodies)) {
  if (!workspace_.obstacles) workspace_.obstacles = std::make_shared<ObstacleSet>();
  for (const auto& b : bodies_) {
    if (!b) throw std::invalid_argument("FclGeometricModel: an agent has no robot body");
  }
}

bool FclGeometricModel::isFree(AgentId a, const double* c) const {
  const RobotBody& b = *bodies_[a];
  return !workspace_.obstacles->collides(b.obstacleBody(), b.pose(c));
}

bool FclGeometricModel::isMotionFree(AgentId a, const double* c0, const double* c1) const {
  const RobotBody& b = *bodies_[a];
  return !sweptCollide(*workspace_.obstacles, b.obstacleBody(), b.pose(c0), b.pose(c1));
}

bool FclGeometricModel::overlap(AgentId a, const double* ca, AgentId b, const double* cb) const {
  const RobotBody& x = *bodies_[a];
  const RobotBody& y = *bodies_[b];
  return collide(x.robotBody(), x.pose(ca), y.robotBody(), y.pose(cb));
}

bool FclGeometricModel::motionsOverlap(AgentId a, const double* ca0, const double* ca1, AgentId b,
                                       const double* cb0, const double* cb1) const {
  const RobotBody& x = *bodies_[a];
  const RobotBody& y = *bodies_[b];
  return sweptCollide(x.robotBody(), x.pose(ca0), x.pose(ca1), y.robotBody(), y.pose(cb0),
                      y.pose(cb1));
}

double FclGeometricModel::boundingRadius(AgentId a) const { return bodies_[a]->radius(); }

}  // namespace mrmp
