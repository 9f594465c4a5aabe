#pragma once
/// \file
/// The geometric model of a team of robots in a workspace, answered with FCL.

#include <memory>
#include <vector>

#include "mrmp/envs/robot_body.hpp"
#include "mrmp/envs/workspace.hpp"
#include "mrmp/geometric_model.hpp"

namespace mrmp {

/// GeometricModel over FCL: each agent has a RobotBody; static obstacles come from a Workspace.
/// Touching and tolerances follow CollisionTolerances of each body (robot-robot tests use both
/// bodies' shrunk forms). Swept tests use the conservative checks of geometry/swept.hpp.
class FclGeometricModel : public GeometricModel {
 public:
  /// `bodies[a]` is agent a's robot type.
  FclGeometricModel(Workspace workspace, std::vector<std::shared_ptr<const RobotBody>> bodies);

  bool isFree(AgentId a, const double* c) const override;
  bool isMotionFree(AgentId a, const double* c0, const double* c1) const override;
  bool overlap(AgentId a, const double* ca, AgentId b, const double* cb) const override;
  bool motionsOverlap(AgentId a, const double* ca0, const double* ca1, AgentId b, const double* cb0,
                      const double* cb1) const override;
  double boundingRadius(AgentId a) const override;

  /// Agent a's robot type.
  const RobotBody& body(AgentId a) const { return *bodies_[a]; }
  /// The workspace.
  const Workspace& workspace() const noexcept { return workspace_; }

 private:
  Workspace workspace_;
  std::vector<std::shared_ptr<const RobotBody>> bodies_;
};

}  // namespace mrmp
