#include "mrmp/envs/robot_body.hpp"

namespace mrmp {

RobotBody::RobotBody(std::string name, std::vector<Shape> shapes, ConfigSpace space,
                     const CollisionTolerances& tolerances)
    : name_(std::move(name)),
      space_(space),
      tolerances_(tolerances),
      for_obstacles_(shapes, tolerances.obstacle),
      for_robots_(shapes, -tolerances.robot) {}

RobotBody RobotBody::square(double side, const CollisionTolerances& tolerances) {
  return RobotBody("square-" + std::to_string(side), {Shape::box(side, side, 1.0)}, ConfigSpace::R2,
                   tolerances);
}

}  // namespace mrmp
