#include "mrmp/viz/svg_layers.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace mrmp::viz {

SvgStyle styleFor(const Scene& scene) {
  double spacing = 0.0;
  for (const RoadmapDrawing& r : scene.roadmaps) {
    if (r.spacing > 0) spacing = spacing > 0 ? std::min(spacing, r.spacing) : r.spacing;
  }
  double radius = 0.0;
  for (const Footprint& f : scene.footprints) {
    if (f.radius > 0) radius = radius > 0 ? std::min(radius, f.radius) : f.radius;
  }
  const double size = std::max(scene.frame.width(), scene.frame.height());
  if (spacing <= 0) spacing = size / 50;
  if (radius <= 0) radius = spacing / 2;
  SvgStyle s;
  s.roadmap_width = std::min(spacing * 0.08, size / 300);
  s.vertex_size = s.roadmap_width * 3;
  s.trail_width = radius * 0.3;
  s.outline_width = radius * 0.05;
  s.marker_size = radius * 0.5;
  return s;
}

std::string agentColour(std::size_t i) {
  // HSL with s = 0.75, l = 0.45, converted to RGB.
  const double h = std::fmod(double(i) * 137.508, 360.0) / 60.0;
  const double s = 0.75, l = 0.45;
  const double c = (1 - std::abs(2 * l - 1)) * s;
  const double x = c * (1 - std::abs(std::fmod(h, 2.0) - 1));
  double r = 0, g = 0, b = 0;
  switch (int(h)) {
    case 0:
      r = c, g = x;
      break;
    case 1:
      r = x, g = c;
      break;
    case 2:
      g = c, b = x;
      break;
    case 3:
      g = x, b = c;
      break;
    case 4:
      r = x, b = c;
      break;
    default:
      r = c, b = x;
      break;
  }
  const double m = l - c / 2;
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", int(std::lround((r + m) * 255)),
                int(std::lround((g + m) * 255)), int(std::lround((b + m) * 255)));
  return text;
}

std::string num(double v) { return svgNumber(v, 4); }

void writeObstacles(std::ostream& out, const Obstacles& obstacles) {
  out << "<g id=\"obstacles\" class=\"obstacles\">";
  if (!obstacles.rects.empty() || !obstacles.polygons.empty()) {
    out << "<path d=\"";
    for (const Rect& r : obstacles.rects) {
      out << 'M' << num(r.x) << ' ' << num(r.y) << 'h' << num(r.w) << 'v' << num(r.h) << 'h'
          << num(-r.w) << 'z';
    }
    for (const auto& polygon : obstacles.polygons) {
      for (std::size_t i = 0; i < polygon.size(); ++i) {
        out << (i == 0 ? 'M' : 'L') << num(polygon[i].x) << ' ' << num(polygon[i].y);
      }
      out << 'z';
    }
    out << "\"/>";
  }
  out << "</g>\n";
}

void writeRoadmaps(std::ostream& out, const Scene& scene, const SvgStyle& style, bool vertices,
                   std::size_t max_vertex_dots) {
  out << "<g id=\"roadmaps\" class=\"roadmap\">";
  for (std::size_t k = 0; k < scene.roadmaps.size(); ++k) {
    const RoadmapDrawing& r = scene.roadmaps[k];
    if (r.segment_ends.empty() && r.vertices.empty()) continue;
    const std::string colour = scene.roadmaps.size() > 1 ? agentColour(k + 7) : "#8a9bb0";
    out << "<g class=\"roadmap-type\"><title>" << xmlEscape(r.label.empty() ? "roadmap" : r.label)
        << ": " << r.vertices.size() << " vertices, " << r.edges << " edges</title>";
    const char* opacity = scene.roadmaps.size() > 1 ? "0.4" : "1";
    out << "<path fill=\"none\" stroke=\"" << colour << "\" stroke-opacity=\"" << opacity
        << "\" stroke-width=\"" << num(style.roadmap_width) << "\" d=\"";
    for (std::size_t i = 0; i + 1 < r.segment_ends.size(); i += 2) {
      const Point& a = r.segment_ends[i];
      const Point& b = r.segment_ends[i + 1];
      out << 'M' << num(a.x) << ' ' << num(a.y) << 'L' << num(b.x) << ' ' << num(b.y);
    }
    out << "\"/>";
    if (vertices && r.vertices.size() <= max_vertex_dots) {
      // Zero-length segments with round caps: one dot per vertex in a single path.
      out << "<path fill=\"none\" stroke=\"" << colour << "\" stroke-opacity=\"" << opacity
          << "\" stroke-linecap=\"round\" "
          << "stroke-width=\"" << num(style.vertex_size) << "\" d=\"";
      for (const Point& p : r.vertices) out << 'M' << num(p.x) << ' ' << num(p.y) << "h0";
      out << "\"/>";
    }
    out << "</g>";
  }
  out << "</g>\n";
}

std::string outlinePoints(const Footprint& footprint) {
  std::string s;
  for (const Point& p : footprint.outline) {
    if (!s.empty()) s += ' ';
    s += num(p.x) + ',' + num(p.y);
  }
  return s;
}

std::string poseTransform(const Pose& pose) {
  constexpr double kDegrees = 57.29577951308232;
  std::string s = "translate(" + num(pose.x) + ' ' + num(pose.y) + ')';
  if (pose.yaw != 0.0) s += " rotate(" + num(pose.yaw * kDegrees) + ')';
  return s;
}

void writeStartsAndGoals(std::ostream& out, const Scene& scene, const SvgStyle& style) {
  out << "<g id=\"goals\">";
  for (std::size_t i = 0; i < scene.agents.size(); ++i) {
    const AgentTrack& a = scene.agents[i];
    const std::string colour = agentColour(i);
    const Pose& goal = scene.configs[a.goal];
    const Pose& start = scene.configs[a.start];
    out << "<g><title>" << xmlEscape(a.name) << ": goal</title><polygon class=\"goal\" points=\""
        << outlinePoints(scene.footprints[a.footprint]) << "\" transform=\"" << poseTransform(goal)
        << "\" fill=\"none\" stroke=\"" << colour << "\" stroke-width=\""
        << num(style.outline_width) << "\" stroke-dasharray=\"" << num(style.outline_width * 3)
        << "\"/></g>";
    out << "<circle class=\"start\" cx=\"" << num(start.x) << "\" cy=\"" << num(start.y)
        << "\" r=\"" << num(style.marker_size / 2) << "\" fill=\"" << colour << "\"><title>"
        << xmlEscape(a.name) << ": start</title></circle>";
  }
  out << "</g>\n";
}

}  // namespace mrmp::viz
