#include "mrmp/experiments/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace mrmp {
namespace {

// Layout in points (1/72 in); the viewBox is in points, so font sizes are print sizes.
constexpr double kPtPerInch = 72.0;
constexpr double kTickFont = SvgPlot::kMinFontPt;  // tick labels and legend
constexpr double kLabelFont = 9.0;                 // axis labels
constexpr double kTitleFont = 10.0;                // title, when shown
constexpr double kLeft = 44.0;                     // room for tick labels and the y label
constexpr double kRight = 14.0;                    // room for the last x tick label
constexpr double kAxisBelow = 28.0;                // x tick labels and the x label
constexpr double kLegendRow = 11.0;
constexpr double kMarkerRadius = 2.4;

// Coordinates and sizes in pt: hundredths are finer than print resolves.
std::string fmt(double v) { return svgNumber(v, 2); }

std::string tickLabel(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", std::abs(v) < 1e-12 ? 0.0 : v);
  return buf;
}

/// 10^d as a tick label: plain for 0.001 to 1000, else 1e-6, 1e6.
std::string decadeLabel(double d) {
  if (d >= -3 && d <= 3) return tickLabel(std::pow(10.0, d));
  return "1e" + tickLabel(d);
}

/// At most this many ticks per axis, whatever the data.
constexpr int kMaxTicks = 12;

/// Round tick positions covering [lo, hi], at most `max_ticks` (none for a non-finite or empty
/// range).
std::vector<double> linearTicks(double lo, double hi, int max_ticks) {
  const double span = hi - lo;
  if (!std::isfinite(span) || !(span > 0)) return {};
  max_ticks = std::max(2, std::min(max_ticks, kMaxTicks));
  const double raw = span / max_ticks;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (const double m : {1.0, 2.0, 5.0, 10.0, 20.0}) {
    step = m * mag;
    if (span / step <= max_ticks) break;
  }
  std::vector<double> out;
  const double first = std::ceil(lo / step - 1e-9) * step;
  for (int i = 0; i <= kMaxTicks; ++i) {
    const double t = first + i * step;
    if (!(t <= hi + step * 1e-9)) break;
    out.push_back(t);
  }
  return out;
}

/// Whether a data point can be drawn: finite, and x > 0 on a log axis.
bool drawable(double x, double y, bool log_x) {
  return std::isfinite(x) && std::isfinite(y) && (!log_x || x > 0);
}

/// A coordinate kept within a few plot sizes of the area (the clip path hides the rest), so
/// far-away points still print as short numbers.
double clampPixel(double v) { return std::max(-1e5, std::min(1e5, v)); }

/// Estimated width of `text` in sans-serif at `size` pt.
double textWidth(const std::string& text, double size) { return 0.55 * size * double(text.size()); }

/// Maps data coordinates to the plot area.
struct Axes {
  bool log_x = false;
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  double left = 0, right = 1, top = 0, bottom = 1;

  double px(double x) const {
    const double v = log_x ? std::log10(x) : x;
    return left + (v - x0) / (x1 - x0) * (right - left);
  }
  double py(double y) const { return bottom - (y - y0) / (y1 - y0) * (bottom - top); }
};

std::string text(double x, double y, double size, const char* anchor, const std::string& body,
                 const std::string& extra = "") {
  return "<text x=\"" + fmt(x) + "\" y=\"" + fmt(y) + "\" font-size=\"" + fmt(size) +
         "\" text-anchor=\"" + anchor + "\"" + extra + ">" + body + "</text>\n";
}

std::string dashAttr(const std::string& dash) {
  return dash.empty() ? "" : "stroke-dasharray=\"" + dash + "\" ";
}

}  // namespace

std::string svgMarker(Marker marker, double x, double y, double r, const std::string& color,
                      double opacity) {
  const std::string fill = "fill=\"" + color + "\" fill-opacity=\"" + fmt(opacity) +
                           "\" stroke=\"white\" stroke-width=\"0.4\"";
  const std::string line = "stroke=\"" + color + "\" stroke-opacity=\"" + fmt(opacity) +
                           "\" stroke-width=\"1.1\" fill=\"none\"";
  const auto poly = [&](std::initializer_list<std::pair<double, double>> pts) {
    std::string d;
    for (const auto& [dx, dy] : pts) d += fmt(x + dx * r) + "," + fmt(y + dy * r) + " ";
    d.pop_back();
    return "<polygon points=\"" + d + "\" " + fill + "/>\n";
  };
  switch (marker) {
    case Marker::None:
      return {};
    case Marker::Circle:
      return "<circle cx=\"" + fmt(x) + "\" cy=\"" + fmt(y) + "\" r=\"" + fmt(r) + "\" " + fill +
             "/>\n";
    case Marker::Square:
      return poly({{-0.85, -0.85}, {0.85, -0.85}, {0.85, 0.85}, {-0.85, 0.85}});
    case Marker::Triangle:
      return poly({{0, -1.15}, {1.0, 0.75}, {-1.0, 0.75}});
    case Marker::Diamond:
      return poly({{0, -1.2}, {1.0, 0}, {0, 1.2}, {-1.0, 0}});
    case Marker::TriangleDown:
      return poly({{0, 1.15}, {1.0, -0.75}, {-1.0, -0.75}});
    case Marker::Cross:
    case Marker::Plus: {
      const double k = marker == Marker::Cross ? 0.85 : 1.1;
      const bool diagonal = marker == Marker::Cross;
      const double a = k * r;
      const std::string l1 = diagonal ? fmt(x - a) + "\" y1=\"" + fmt(y - a) + "\" x2=\"" +
                                            fmt(x + a) + "\" y2=\"" + fmt(y + a)
                                      : fmt(x - a) + "\" y1=\"" + fmt(y) + "\" x2=\"" + fmt(x + a) +
                                            "\" y2=\"" + fmt(y);
      const std::string l2 = diagonal ? fmt(x - a) + "\" y1=\"" + fmt(y + a) + "\" x2=\"" +
                                            fmt(x + a) + "\" y2=\"" + fmt(y - a)
                                      : fmt(x) + "\" y1=\"" + fmt(y - a) + "\" x2=\"" + fmt(x) +
                                            "\" y2=\"" + fmt(y + a);
      return "<line x1=\"" + l1 + "\" " + line + "/>\n<line x1=\"" + l2 + "\" " + line + "/>\n";
    }
  }
  return {};
}

SvgPlot::SvgPlot(std::string title, std::string x_label, std::string y_label)
    : title_(std::move(title)), x_label_(std::move(x_label)), y_label_(std::move(y_label)) {}

bool SvgPlot::empty() const {
  for (const PlotSeries& s : series_) {
    for (const auto& [x, y] : s.points) {
      if (drawable(x, y, log_x_)) return false;
    }
  }
  return true;
}

std::string SvgPlot::render() const {
  // Data bounds (x in log10 units on a log axis).
  double xmin = std::numeric_limits<double>::infinity();
  double xmax = -xmin;
  double ymin = xmin;
  double ymax = -xmin;
  for (const PlotSeries& s : series_) {
    for (const auto& [x, y] : s.points) {
      if (!drawable(x, y, log_x_)) continue;
      const double v = log_x_ ? std::log10(x) : x;
      xmin = std::min(xmin, v);
      xmax = std::max(xmax, v);
      ymin = std::min(ymin, y);
      ymax = std::max(ymax, y);
    }
  }
  for (const double y : reference_y_) {
    if (!std::isfinite(y)) continue;
    ymin = std::min(ymin, y);
    ymax = std::max(ymax, y);
  }
  if (!std::isfinite(xmin)) {
    xmin = 0;
    xmax = 1;
  }
  if (!std::isfinite(ymin)) {
    ymin = 0;
    ymax = 1;
  }

  // Layout: title and note (when shown), plot area, x axis, legend rows.
  const double width = std::max(1.0, width_in_) * kPtPerInch;
  const bool note = show_title_ && !note_.empty();
  const double top = show_title_ ? (note ? 34.0 : 20.0) : 8.0;
  const double plot_h = 0.58 * width;
  std::vector<const PlotSeries*> legend;
  double entry_w = 0;
  for (const PlotSeries& s : series_) {
    if (s.label.empty()) continue;
    legend.push_back(&s);
    entry_w = std::max(entry_w, 24.0 + textWidth(s.label, kTickFont) + 10.0);
  }
  const int columns = legend.empty() ? 1 : std::max(1, int((width - 16.0) / entry_w));
  const int rows = int((legend.size() + columns - 1) / columns);
  const double legend_top = top + plot_h + kAxisBelow + 4.0;
  const double height = legend_top + rows * kLegendRow + 4.0;

  Axes a;
  a.log_x = log_x_;
  a.left = kLeft;
  a.right = width - kRight;
  a.top = top;
  a.bottom = top + plot_h;
  if (log_x_) {
    a.x0 = std::floor(xmin);
    a.x1 = std::max(std::ceil(xmax), a.x0 + 1);
  } else {
    const double pad = xmax > xmin ? 0.04 * (xmax - xmin) : 1.0;
    a.x0 = xmin - pad;
    a.x1 = xmax + pad;
  }
  if (!std::isfinite(a.x1 - a.x0)) {
    // Data spanning more than a double (e.g. -1e308 and 1e308): no usable scale.
    a.x0 = 0;
    a.x1 = 1;
  }
  if (y_range_ && std::isfinite(y_range_->second - y_range_->first) &&
      y_range_->second > y_range_->first) {
    a.y0 = y_range_->first;
    a.y1 = y_range_->second;
  } else {
    const double pad = ymax > ymin ? 0.06 * (ymax - ymin) : std::max(1.0, std::abs(ymax) * 0.1);
    a.y0 = ymin - pad;
    a.y1 = ymax + pad;
    if (!std::isfinite(a.y1 - a.y0)) {
      a.y0 = 0;
      a.y1 = 1;
    }
  }

  char size[96];
  std::snprintf(size, sizeof size, "width=\"%.3fin\" height=\"%.3fin\"", width / kPtPerInch,
                height / kPtPerInch);
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" " + std::string(size) +
                    " viewBox=\"0 0 " + fmt(width) + " " + fmt(height) +
                    "\" font-family=\"Helvetica, Arial, sans-serif\" font-size=\"" +
                    fmt(kTickFont) + "\">\n";
  svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  if (show_title_) {
    svg += text(width / 2, 13, kTitleFont, "middle", xmlEscape(title_));
    if (note) svg += text(width / 2, 26, kTickFont, "middle", xmlEscape(note_), " fill=\"#555\"");
  }
  const double plot_w = a.right - a.left;
  // Grid and ticks: (position, label).
  std::vector<std::pair<double, std::string>> xt;
  if (log_x_) {
    // One tick per decade, or per several decades for a wide range or a narrow plot. Positions
    // come from the exponent, so 1e308 and beyond need no double that overflows.
    const int max_ticks = std::max(2, std::min(kMaxTicks, int(plot_w / 30.0)));
    const double step = std::max(1.0, std::ceil((a.x1 - a.x0) / max_ticks));
    for (int i = 0; i <= kMaxTicks && a.x0 + i * step <= a.x1 + 1e-9; ++i) {
      const double d = a.x0 + i * step;
      xt.emplace_back(a.left + (d - a.x0) / (a.x1 - a.x0) * plot_w, decadeLabel(d));
    }
  } else {
    for (const double t : linearTicks(a.x0, a.x1, int(plot_w / 32.0))) {
      xt.emplace_back(a.px(t), tickLabel(t));
    }
  }
  for (const auto& [x, label] : xt) {
    svg += "<line x1=\"" + fmt(x) + "\" y1=\"" + fmt(a.top) + "\" x2=\"" + fmt(x) + "\" y2=\"" +
           fmt(a.bottom) + "\" stroke=\"#e3e3e3\" stroke-width=\"0.4\"/>\n";
    svg += text(x, a.bottom + 10, kTickFont, "middle", label);
  }
  for (const double t : linearTicks(a.y0, a.y1, int(plot_h / 20.0))) {
    const double y = a.py(t);
    svg += "<line x1=\"" + fmt(a.left) + "\" y1=\"" + fmt(y) + "\" x2=\"" + fmt(a.right) +
           "\" y2=\"" + fmt(y) + "\" stroke=\"#e3e3e3\" stroke-width=\"0.4\"/>\n";
    svg += text(a.left - 3, y + 2.8, kTickFont, "end", tickLabel(t));
  }
  svg += "<rect x=\"" + fmt(a.left) + "\" y=\"" + fmt(a.top) + "\" width=\"" + fmt(plot_w) +
         "\" height=\"" + fmt(plot_h) + "\" fill=\"none\" stroke=\"#333\" stroke-width=\"0.6\"/>\n";
  svg += text((a.left + a.right) / 2, a.bottom + 23, kLabelFont, "middle",
              xmlEscape(x_label_) + (log_x_ ? " (log scale)" : ""));
  svg += "<text transform=\"translate(10 " + fmt((a.top + a.bottom) / 2) +
         ") rotate(-90)\" font-size=\"" + fmt(kLabelFont) + "\" text-anchor=\"middle\">" +
         xmlEscape(y_label_) + "</text>\n";
  for (const double y : reference_y_) {
    if (!std::isfinite(y)) continue;
    const double py = clampPixel(a.py(y));
    svg += "<line x1=\"" + fmt(a.left) + "\" y1=\"" + fmt(py) + "\" x2=\"" + fmt(a.right) +
           "\" y2=\"" + fmt(py) + "\" stroke=\"#777\" stroke-width=\"0.6\" " +
           "stroke-dasharray=\"2,2\"/>\n";
  }
  // Series, clipped to the plot area (a little beyond, so markers on the frame stay whole).
  svg += "<clipPath id=\"area\"><rect x=\"" + fmt(a.left - 3) + "\" y=\"" + fmt(a.top - 3) +
         "\" width=\"" + fmt(plot_w + 6) + "\" height=\"" + fmt(plot_h + 6) + "\"/></clipPath>\n";
  svg += "<g clip-path=\"url(#area)\">\n";
  for (std::size_t si = 0; si < series_.size(); ++si) {
    const PlotSeries& s = series_[si];
    std::vector<std::pair<double, double>> pts;
    for (const auto& p : s.points) {
      if (drawable(p.first, p.second, log_x_)) {
        pts.emplace_back(clampPixel(a.px(p.first) + s.x_offset_pt), clampPixel(a.py(p.second)));
      }
    }
    if (pts.empty()) continue;
    if (s.style != PlotStyle::Points) {
      std::string d;
      for (std::size_t i = 0; i < pts.size(); ++i) {
        if (i > 0 && s.style == PlotStyle::Step) {
          d += " " + fmt(pts[i].first) + "," + fmt(pts[i - 1].second);
        }
        d += " " + fmt(pts[i].first) + "," + fmt(pts[i].second);
      }
      svg += "<polyline fill=\"none\" stroke=\"" + s.color + "\" stroke-width=\"1.1\" " +
             dashAttr(s.dash) + "stroke-opacity=\"" + fmt(s.opacity) + "\" points=\"" + d +
             "\"/>\n";
    }
    if (s.marker == Marker::None) continue;
    const bool every = s.style == PlotStyle::Points || s.style == PlotStyle::LinePoints ||
                       s.max_markers == 0 || pts.size() <= s.max_markers;
    if (every) {
      for (const auto& [x, y] : pts)
        svg += svgMarker(s.marker, x, y, kMarkerRadius, s.color, s.opacity);
      continue;
    }
    // A few markers spread along the series, each series at its own phase so that markers of
    // coinciding series do not hide each other.
    const double phase = 0.25 * double(si % 4);
    for (std::size_t k = 0; k < s.max_markers; ++k) {
      const auto i =
          std::size_t((double(k) + 0.5 + phase) * double(pts.size()) / double(s.max_markers + 1));
      const auto& [x, y] = pts[std::min(i, pts.size() - 1)];
      svg += svgMarker(s.marker, x, y, kMarkerRadius, s.color, s.opacity);
    }
  }
  svg += "</g>\n";
  // Legend under the plot, in columns.
  for (std::size_t i = 0; i < legend.size(); ++i) {
    const PlotSeries& s = *legend[i];
    const double x = 8.0 + double(i % std::size_t(columns)) * entry_w;
    const double y = legend_top + double(i / std::size_t(columns)) * kLegendRow + 4.0;
    if (s.style != PlotStyle::Points) {
      svg += "<line x1=\"" + fmt(x) + "\" y1=\"" + fmt(y) + "\" x2=\"" + fmt(x + 18) + "\" y2=\"" +
             fmt(y) + "\" stroke=\"" + s.color + "\" stroke-width=\"1.1\" " + dashAttr(s.dash) +
             "/>\n";
    }
    const Marker m =
        s.marker == Marker::None && s.style == PlotStyle::Points ? Marker::Circle : s.marker;
    svg += svgMarker(m, x + 9, y, kMarkerRadius, s.color, 1.0);
    svg += text(x + 24, y + 2.8, kTickFont, "start", xmlEscape(s.label));
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace mrmp
