#pragma once
/// \file
/// Robot outlines projected on the plane.

#include "mrmp/envs/robot_body.hpp"
#include "mrmp/viz/scene.hpp"

namespace mrmp::viz {

/// The outline of `body` in its base frame, seen from above and drawn in `frame`'s orientation:
/// the convex hull of its collision geometry projected on the plane (box corners, mesh vertices,
/// circles of spheres and cylinder caps as 48-gons around them). The study's square robot gives
/// its square.
Footprint footprintOf(const RobotBody& body, const Frame& frame);

}  // namespace mrmp::viz
