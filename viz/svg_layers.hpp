#pragma once
/// \file
/// The SVG markup shared by the static pictures and the animation: numbers, colours, and the
/// layers that do not move (obstacles, roadmaps, starts and goals).

#include <cstddef>
#include <ostream>
#include <string>

#include "mrmp/svg_text.hpp"
#include "mrmp/viz/scene.hpp"

namespace mrmp::viz {

/// Line widths and marker sizes of a scene, in its units.
struct SvgStyle {
  double roadmap_width = 0.02;  ///< roadmap edges
  double vertex_size = 0.06;    ///< roadmap vertex dots
  double trail_width = 0.1;     ///< agent trails
  double outline_width = 0.03;  ///< agent outlines
  double marker_size = 0.2;     ///< start dots, conflict rings
};

/// Sizes that suit `scene`: from its finest roadmap spacing and its smallest robot.
SvgStyle styleFor(const Scene& scene);

/// Agent i's colour, "#rrggbb" (hues spread by the golden angle, so neighbours differ).
std::string agentColour(std::size_t i);

/// `v` with at most 4 decimals and no trailing zeros ("2", "0.25", "-1.5"): svgNumber(v, 4).
std::string num(double v);

/// <g id="obstacles">: rectangles and polygons in one path.
void writeObstacles(std::ostream& out, const Obstacles& obstacles);

/// <g id="roadmaps">: each roadmap's segments as one path (and its vertices as dots when
/// `vertices` and there are at most `max_vertex_dots` of them).
void writeRoadmaps(std::ostream& out, const Scene& scene, const SvgStyle& style, bool vertices,
                   std::size_t max_vertex_dots);

/// <g id="goals">: each agent's outline, dashed, at its goal, and a dot at its start.
void writeStartsAndGoals(std::ostream& out, const Scene& scene, const SvgStyle& style);

/// The `points` attribute value of a footprint outline.
std::string outlinePoints(const Footprint& footprint);

/// The `transform` attribute value of a pose: "translate(x y) rotate(degrees)".
std::string poseTransform(const Pose& pose);

}  // namespace mrmp::viz
