#pragma once
/// \file
/// A static SVG picture of a scene at one time.

#include <ostream>

#include "mrmp/viz/scene.hpp"

namespace mrmp::viz {

/// What writeSvg draws.
struct SvgOptions {
  double time = 0.0;        ///< the agents' time (clamped to the plan's horizon)
  double width_px = 800.0;  ///< size of the larger side, in pixels
  bool trails = true;       ///< each agent's path up to `time`
  bool vertex_dots = true;  ///< roadmap vertices as dots (up to 100,000 of them)
};

/// Writes a standalone SVG document: obstacles, roadmaps, each agent's start (dot) and goal
/// (dashed outline), its trail, its outline at `options.time` (agent id on hover, as a <title>)
/// and a red ring around every conflict shown at that time (showsConflict), its agents'
/// outlines red. With no agents it is a picture of the roadmaps.
void writeSvg(std::ostream& out, const Scene& scene, const SvgOptions& options = {});

}  // namespace mrmp::viz
