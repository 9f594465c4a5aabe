#pragma once
/// \file
/// Roadmaps as line drawings.

#include <string>

#include "mrmp/roadmap.hpp"
#include "mrmp/viz/scene.hpp"

namespace mrmp::viz {

/// The vertices and edges of `roadmap` (the first two coordinates of each configuration) in
/// `frame`. Edges along the same horizontal or vertical line that touch are merged into one
/// segment, so a lattice roadmap takes a segment per run of its rows and columns.
RoadmapDrawing drawRoadmap(const Roadmap& roadmap, const Frame& frame, std::string label = {});

}  // namespace mrmp::viz
