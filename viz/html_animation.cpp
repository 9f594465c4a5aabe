#include "mrmp/viz/html_animation.hpp"

#include <algorithm>
#include <cstdio>
#include <string>

#include "mrmp/viz/detail/animation_script.hpp"
#include "mrmp/viz/svg_layers.hpp"

namespace mrmp::viz {
namespace {

// Runs before anything else, so that errors in the page's own script are caught too.
constexpr const char* kErrorCollector = R"(<script>
window.mrmpErrors = [];
(function () {
  function show() {
    var e = document.getElementById('mrmp-errors');
    if (e && window.mrmpErrors.length) {
      e.hidden = false;
      e.textContent = 'Script errors:\n' + window.mrmpErrors.join('\n');
    }
  }
  window.addEventListener('error', function (e) {
    window.mrmpErrors.push(String(e.message) + ' (line ' + e.lineno + ')');
    show();
  });
  window.addEventListener('unhandledrejection', function (e) {
    window.mrmpErrors.push('unhandled rejection: ' + e.reason);
    show();
  });
  document.addEventListener('DOMContentLoaded', show);
})();
</script>
)";

constexpr const char* kStyle = R"(<style>
body { font: 14px/1.4 system-ui, sans-serif; margin: 0; color: #1b1f27; background: #eceff4; }
header { padding: 8px 14px; background: #2e3440; color: #eceff4; }
header h1 { font-size: 16px; display: inline; margin: 0 12px 0 0; }
.good { color: #a3d98b; } .bad { color: #ff8080; font-weight: bold; }
#controls { display: flex; flex-wrap: wrap; align-items: center; gap: 8px; padding: 8px 14px; }
#timeline { position: relative; flex: 1 1 260px; min-width: 200px; }
#slider { width: 100%; margin: 0; }
#conflict-ticks { position: relative; height: 6px; }
#conflict-ticks span { position: absolute; width: 2px; height: 6px; background: #e00000; }
#time { font-variant-numeric: tabular-nums; min-width: 9em; }
main { display: flex; flex-wrap: wrap; gap: 12px; padding: 0 14px 14px; align-items: flex-start; }
#stage { position: relative; flex: 0 1 auto; background: #fff; border: 1px solid #c8ced9;
         cursor: grab; }
#stage svg, #stage canvas { position: absolute; left: 0; top: 0; width: 100%; height: 100%; }
#trail-canvas { opacity: 0.45; pointer-events: none; will-change: transform; }
#dynamic { pointer-events: none; will-change: transform; }
#dynamic .agent { pointer-events: visiblePainted; }
.obstacles { fill: #3b4252; }
.agent polygon { fill-opacity: 0.85; stroke: #1b1f27; }
.agent .dot { fill: none; stroke-width: 5px; stroke-linecap: round; vector-effect: non-scaling-stroke; }
.agent.hit polygon { stroke: #e00000; stroke-width: 3px; vector-effect: non-scaling-stroke; }
.conflict { fill: #ff0000; fill-opacity: 0.15; stroke: #e00000; }
.label { fill: #1b1f27; text-anchor: middle; dominant-baseline: central; pointer-events: none;
         font-family: sans-serif; paint-order: stroke; stroke: #fff; stroke-width: 0.02; }
#side { flex: 1 1 280px; max-height: 80vh; overflow: auto; }
#side h2 { font-size: 15px; margin: 4px 0; }
#conflict-list { padding-left: 22px; margin: 0; }
#conflict-list button { font-size: 12px; }
#mrmp-errors { color: #b00000; background: #fff0f0; padding: 8px; margin: 0 14px; }
</style>
)";

// JSON string literal; '<' escaped so that no "</script>" can end the data block.
std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += char(c);
    } else if (c < 0x20 || c == '<' || c == '>' || c == '&') {
      static const char* hex = "0123456789abcdef";
      out += "\\u00";
      out += hex[c >> 4];
      out += hex[c & 15];
    } else {
      out += char(c);
    }
  }
  return out + "\"";
}

void writeData(std::ostream& out, const Scene& scene, const SvgStyle& style, double speed) {
  const Frame& f = scene.frame;
  out << "{\"title\":" << jsonString(scene.title) << ",\"horizon\":" << scene.horizon
      << ",\"speed\":" << num(speed) << ",\"frame\":[" << num(f.min_x) << ',' << num(f.min_y) << ','
      << num(f.max_x) << ',' << num(f.max_y) << ',' << (f.y_up ? 1 : 0) << ']';
  out << ",\"style\":{\"trail\":" << num(style.trail_width)
      << ",\"outline\":" << num(style.outline_width) << ",\"marker\":" << num(style.marker_size)
      << '}';
  out << ",\"footprints\":[";
  for (std::size_t i = 0; i < scene.footprints.size(); ++i) {
    const Footprint& fp = scene.footprints[i];
    out << (i ? "," : "") << "{\"name\":" << jsonString(fp.name)
        << ",\"points\":" << jsonString(outlinePoints(fp)) << ",\"radius\":" << num(fp.radius)
        << '}';
  }
  out << "],\"cfg\":[";
  bool any_yaw = false;
  for (std::size_t i = 0; i < scene.configs.size(); ++i) {
    out << (i ? "," : "") << num(scene.configs[i].x) << ',' << num(scene.configs[i].y);
    any_yaw = any_yaw || scene.configs[i].yaw != 0.0;
  }
  out << ']';
  if (any_yaw) {
    out << ",\"yaw\":[";
    for (std::size_t i = 0; i < scene.configs.size(); ++i) {
      char text[32];
      std::snprintf(text, sizeof text, "%.6g", scene.configs[i].yaw);
      out << (i ? "," : "") << text;
    }
    out << ']';
  }
  out << ",\"colours\":[";
  for (std::size_t i = 0; i < scene.agents.size(); ++i) {
    out << (i ? ",\"" : "\"") << agentColour(i) << '"';
  }
  out << "],\"agents\":[";
  for (std::size_t i = 0; i < scene.agents.size(); ++i) {
    const AgentTrack& a = scene.agents[i];
    out << (i ? "," : "") << "\n{\"name\":" << jsonString(a.name) << ",\"fp\":" << a.footprint
        << ",\"k\":[";
    for (std::size_t j = 0; j < a.keys.size(); ++j) out << (j ? "," : "") << a.keys[j].config;
    out << "],\"d\":[";
    for (std::size_t j = 1; j < a.keys.size(); ++j) {
      out << (j > 1 ? "," : "") << a.keys[j].time - a.keys[j - 1].time;
    }
    out << "]}";
  }
  out << "],\"conflicts\":[";
  for (std::size_t i = 0; i < scene.conflicts.size(); ++i) {
    const ConflictEpisode& c = scene.conflicts[i];
    out << (i ? "," : "") << '[' << c.a << ',' << c.b << ',' << num(c.t0) << ',' << num(c.t1) << ','
        << num(c.where.x) << ',' << num(c.where.y) << ','
        << (c.first_kind == ConflictKind::Motion ? 1 : 0) << ']';
  }
  out << "],\"truncated\":" << (scene.conflicts_truncated ? "true" : "false") << "}";
}

}  // namespace

void writeHtmlAnimation(std::ostream& out, const Scene& scene, const HtmlOptions& o) {
  const SvgStyle style = styleFor(scene);
  const double w = scene.frame.width(), h = scene.frame.height();
  const double pad = std::max(w, h) * 0.02;
  const std::string view_box =
      num(-pad) + ' ' + num(-pad) + ' ' + num(w + 2 * pad) + ' ' + num(h + 2 * pad);
  const std::string title = xmlEscape(scene.title);
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      << "<title>" << title << "</title>\n"
      << kErrorCollector << kStyle << "</head>\n<body>\n";

  out << "<header><h1>" << title << "</h1><span id=\"summary\">" << scene.agents.size()
      << " agents, " << scene.horizon << " timesteps, ";
  if (scene.conflicts.empty()) {
    out << "<span class=\"good\">no conflicts</span>";
  } else {
    out << "<span class=\"bad\">" << scene.conflicts.size()
        << (scene.conflicts_truncated ? "+" : "")
        << (scene.conflicts.size() == 1 ? " conflict" : " conflicts") << "</span>";
  }
  out << "</span></header>\n";
  out << "<div id=\"controls\"><button id=\"play\">Play</button>"
      << "<button id=\"back\" title=\"Step back (left arrow)\">&#9664;</button>"
      << "<button id=\"fwd\" title=\"Step forward (right arrow)\">&#9654;</button>"
      << "<label>speed <select id=\"speed\"></select></label>"
      << "<div id=\"timeline\"><input type=\"range\" id=\"slider\" min=\"0\" max=\""
      << scene.horizon << "\" step=\"any\" value=\"0\"><div id=\"conflict-ticks\"></div></div>"
      << "<span id=\"time\"></span>"
      << "<label><input type=\"checkbox\" id=\"show-trails\" checked> trails</label>"
      << "<label><input type=\"checkbox\" id=\"show-roadmap\" checked> roadmap</label>"
      << "<label><input type=\"checkbox\" id=\"show-labels\"> ids</label></div>\n";
  out << "<pre id=\"mrmp-errors\" hidden></pre>\n";

  // The stage keeps the scene's aspect ratio within the window.
  const double aspect = (w + 2 * pad) / (h + 2 * pad);
  out << "<main><div id=\"stage\" style=\"aspect-ratio: " << num(aspect)
      << "; width: min(calc(100vw - 30px), calc(82vh * " << num(aspect) << "));\">\n";
  out << "<svg id=\"static\" xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"" << view_box
      << "\">\n<rect x=\"0\" y=\"0\" width=\"" << num(w) << "\" height=\"" << num(h)
      << "\" fill=\"#ffffff\" stroke=\"#2e3440\" stroke-width=\"" << num(std::max(w, h) / 400)
      << "\"/>\n";
  writeObstacles(out, scene.obstacles);
  writeRoadmaps(out, scene, style, true, o.max_vertex_dots);
  writeStartsAndGoals(out, scene, style);
  out << "</svg>\n<canvas id=\"trail-canvas\"></canvas>\n"
      << "<svg id=\"dynamic\" xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"" << view_box
      << "\"><g id=\"agents\"></g><g id=\"labels\"></g>"
      << "<g id=\"conflicts\"></g></svg>\n</div>\n";
  out << "<div id=\"side\"><h2>Conflicts</h2><ol id=\"conflict-list\"></ol>";
  for (const RoadmapDrawing& r : scene.roadmaps) {
    out << "<p>" << (r.label.empty() ? "roadmap" : xmlEscape(r.label)) << ": " << r.edges
        << " edges" << (r.segment_ends.empty() && r.edges > 0 ? " (too many to draw)" : "")
        << "</p>";
  }
  out << "</div></main>\n";
  out << "<script type=\"application/json\" id=\"mrmp-data\">";
  writeData(out, scene, style, o.speed);
  out << "</script>\n<script>\n" << detail::animationScript() << "</script>\n</body>\n</html>\n";
}

}  // namespace mrmp::viz
