#include "mrmp/viz/svg_scene.hpp"

#include <algorithm>
#include <vector>

#include "mrmp/viz/svg_layers.hpp"

namespace mrmp::viz {
namespace {

void writeTrail(std::ostream& out, const Scene& scene, const AgentTrack& a, double t,
                const std::string& colour, const SvgStyle& style) {
  std::string points;
  for (const Keyframe& k : a.keys) {
    if (k.time >= t) break;
    const Pose& p = scene.configs[k.config];
    points += num(p.x) + ',' + num(p.y) + ' ';
  }
  const Pose now = poseAt(scene, a, t);
  points += num(now.x) + ',' + num(now.y);
  out << "<polyline class=\"trail\" points=\"" << points << "\" fill=\"none\" stroke=\"" << colour
      << "\" stroke-opacity=\"0.45\" stroke-linecap=\"round\" stroke-linejoin=\"round\" "
      << "stroke-width=\"" << num(style.trail_width) << "\"/>";
}

}  // namespace

void writeSvg(std::ostream& out, const Scene& scene, const SvgOptions& o) {
  const SvgStyle style = styleFor(scene);
  const double w = scene.frame.width(), h = scene.frame.height();
  const double pad = std::max(w, h) * 0.02;
  const double scale = o.width_px / (std::max(w, h) + 2 * pad);
  const double t = std::clamp(o.time, 0.0, double(scene.horizon));
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num((w + 2 * pad) * scale)
      << "\" height=\"" << num((h + 2 * pad) * scale) << "\" viewBox=\"" << num(-pad) << ' '
      << num(-pad) << ' ' << num(w + 2 * pad) << ' ' << num(h + 2 * pad) << "\">\n";
  out << "<title>" << xmlEscape(scene.title) << (scene.agents.empty() ? "" : " at time " + num(t))
      << "</title>\n";
  out << "<rect x=\"0\" y=\"0\" width=\"" << num(w) << "\" height=\"" << num(h)
      << "\" fill=\"#ffffff\" stroke=\"#2e3440\" stroke-width=\"" << num(std::max(w, h) / 400)
      << "\"/>\n";
  out << "<g fill=\"#3b4252\">";
  writeObstacles(out, scene.obstacles);
  out << "</g>";
  writeRoadmaps(out, scene, style, o.vertex_dots, 100000);
  writeStartsAndGoals(out, scene, style);

  std::vector<bool> in_conflict(scene.agents.size(), false);
  std::vector<const ConflictEpisode*> shown;
  for (const ConflictEpisode& c : scene.conflicts) {
    if (!showsConflict(c, t)) continue;
    shown.push_back(&c);
    if (c.a < in_conflict.size()) in_conflict[c.a] = true;
    if (c.b < in_conflict.size()) in_conflict[c.b] = true;
  }
  if (o.trails) {
    out << "<g id=\"trails\">";
    for (std::size_t i = 0; i < scene.agents.size(); ++i) {
      writeTrail(out, scene, scene.agents[i], t, agentColour(i), style);
    }
    out << "</g>\n";
  }
  out << "<g id=\"agents\">";
  for (std::size_t i = 0; i < scene.agents.size(); ++i) {
    const AgentTrack& a = scene.agents[i];
    const bool hit = in_conflict[i];
    out << "<g class=\"agent\" data-agent=\"" << i << "\" transform=\""
        << poseTransform(poseAt(scene, a, t)) << "\"><title>" << xmlEscape(a.name)
        << "</title><polygon points=\"" << outlinePoints(scene.footprints[a.footprint])
        << "\" fill=\"" << agentColour(i) << "\" fill-opacity=\"0.85\" stroke=\""
        << (hit ? "#e00000" : "#1b1f27") << "\" stroke-width=\""
        << num(style.outline_width * (hit ? 3 : 1)) << "\"/></g>";
  }
  out << "</g>\n<g id=\"conflicts\">";
  for (const ConflictEpisode* c : shown) {
    const double r = std::max(scene.footprints[scene.agents[c->a].footprint].radius,
                              scene.footprints[scene.agents[c->b].footprint].radius) *
                     1.6;
    out << "<circle class=\"conflict\" cx=\"" << num(c->where.x) << "\" cy=\"" << num(c->where.y)
        << "\" r=\"" << num(r) << "\" fill=\"#ff0000\" fill-opacity=\"0.15\" stroke=\"#e00000\" "
        << "stroke-width=\"" << num(style.outline_width * 2) << "\"><title>"
        << xmlEscape(describe(scene, *c)) << "</title></circle>";
  }
  out << "</g>\n</svg>\n";
}

}  // namespace mrmp::viz
