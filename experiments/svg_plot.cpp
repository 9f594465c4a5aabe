#include "experiments/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace mrmp {
namespace {

constexpr double kWidth = 860;
constexpr double kHeight = 500;
constexpr double kLeft = 80;
constexpr double kRight = 640;  // the legend sits right of the plot area
constexpr double kTop = 60;
constexpr double kBottom = 440;

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

std::string tickLabel(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", std::abs(v) < 1e-12 ? 0.0 : v);
  return buf;
}

/// At most this many ticks per axis, whatever the data.
constexpr int kMaxTicks = 12;

/// Round tick positions covering [lo, hi] (none for a non-finite or empty range).
std::vector<double> linearTicks(double lo, double hi) {
  const double span = hi - lo;
  if (!std::isfinite(span) || !(span > 0)) return {};
  const double raw = span / 6.0;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * mag;
    if (span / step <= 8.0) break;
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

/// A pixel coordinate kept within a few plot sizes of the area (the clip path hides the rest),
/// so far-away points still print as short numbers.
double clampPixel(double v) { return std::max(-1e5, std::min(1e5, v)); }

/// Maps data coordinates to the plot area.
struct Axes {
  bool log_x = false;
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;

  double px(double x) const {
    const double v = log_x ? std::log10(x) : x;
    return kLeft + (v - x0) / (x1 - x0) * (kRight - kLeft);
  }
  double py(double y) const { return kBottom - (y - y0) / (y1 - y0) * (kBottom - kTop); }
};

}  // namespace

std::string xmlEscape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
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
  Axes a;
  a.log_x = log_x_;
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

  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + fmt(kWidth) +
                    "\" height=\"" + fmt(kHeight) + "\" viewBox=\"0 0 " + fmt(kWidth) + " " +
                    fmt(kHeight) + "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg += "<text x=\"" + fmt(kWidth / 2) + "\" y=\"24\" text-anchor=\"middle\" font-size=\"16\">" +
         xmlEscape(title_) + "</text>\n";
  if (!note_.empty()) {
    svg += "<text x=\"" + fmt(kWidth / 2) + "\" y=\"44\" text-anchor=\"middle\" fill=\"#555\">" +
           xmlEscape(note_) + "</text>\n";
  }
  // Grid and ticks: (pixel, label).
  std::vector<std::pair<double, std::string>> xt;
  if (log_x_) {
    // One tick per decade, or per several decades for a wide range. Positions come from the
    // exponent, so 1e308 and beyond need no double that overflows.
    const double step = std::max(1.0, std::ceil((a.x1 - a.x0) / kMaxTicks));
    for (int i = 0; i <= kMaxTicks && a.x0 + i * step <= a.x1 + 1e-9; ++i) {
      const double d = a.x0 + i * step;
      const double x = kLeft + (d - a.x0) / (a.x1 - a.x0) * (kRight - kLeft);
      const double t = std::pow(10.0, d);
      xt.emplace_back(x, std::isfinite(t) ? tickLabel(t) : "1e" + tickLabel(d));
    }
  } else {
    for (const double t : linearTicks(a.x0, a.x1)) xt.emplace_back(a.px(t), tickLabel(t));
  }
  for (const auto& [x, label] : xt) {
    svg += "<line x1=\"" + fmt(x) + "\" y1=\"" + fmt(kTop) + "\" x2=\"" + fmt(x) + "\" y2=\"" +
           fmt(kBottom) + "\" stroke=\"#e5e5e5\"/>\n";
    svg += "<text x=\"" + fmt(x) + "\" y=\"" + fmt(kBottom + 18) + "\" text-anchor=\"middle\">" +
           label + "</text>\n";
  }
  for (const double t : linearTicks(a.y0, a.y1)) {
    const double y = a.py(t);
    svg += "<line x1=\"" + fmt(kLeft) + "\" y1=\"" + fmt(y) + "\" x2=\"" + fmt(kRight) +
           "\" y2=\"" + fmt(y) + "\" stroke=\"#e5e5e5\"/>\n";
    svg += "<text x=\"" + fmt(kLeft - 6) + "\" y=\"" + fmt(y + 4) + "\" text-anchor=\"end\">" +
           tickLabel(t) + "</text>\n";
  }
  svg += "<rect x=\"" + fmt(kLeft) + "\" y=\"" + fmt(kTop) + "\" width=\"" + fmt(kRight - kLeft) +
         "\" height=\"" + fmt(kBottom - kTop) + "\" fill=\"none\" stroke=\"#333\"/>\n";
  svg += "<text x=\"" + fmt((kLeft + kRight) / 2) + "\" y=\"" + fmt(kBottom + 40) +
         "\" text-anchor=\"middle\">" + xmlEscape(x_label_) + (log_x_ ? " (log scale)" : "") +
         "</text>\n";
  svg += "<text transform=\"translate(22 " + fmt((kTop + kBottom) / 2) +
         ") rotate(-90)\" text-anchor=\"middle\">" + xmlEscape(y_label_) + "</text>\n";
  for (const double y : reference_y_) {
    if (!std::isfinite(y)) continue;
    const double py = clampPixel(a.py(y));
    svg += "<line x1=\"" + fmt(kLeft) + "\" y1=\"" + fmt(py) + "\" x2=\"" + fmt(kRight) +
           "\" y2=\"" + fmt(py) + "\" stroke=\"#888\" stroke-dasharray=\"2,3\"/>\n";
  }
  // Series, clipped to the plot area.
  svg += "<clipPath id=\"area\"><rect x=\"" + fmt(kLeft) + "\" y=\"" + fmt(kTop) + "\" width=\"" +
         fmt(kRight - kLeft) + "\" height=\"" + fmt(kBottom - kTop) + "\"/></clipPath>\n";
  svg += "<g clip-path=\"url(#area)\">\n";
  for (const PlotSeries& s : series_) {
    std::vector<std::pair<double, double>> pts;
    for (const auto& p : s.points) {
      if (drawable(p.first, p.second, log_x_)) {
        pts.emplace_back(clampPixel(a.px(p.first)), clampPixel(a.py(p.second)));
      }
    }
    if (pts.empty()) continue;
    const std::string opacity = fmt(s.opacity);
    if (s.style != PlotStyle::Points) {
      std::string d;
      for (std::size_t i = 0; i < pts.size(); ++i) {
        if (i > 0 && s.style == PlotStyle::Step)
          d += " " + fmt(pts[i].first) + "," + fmt(pts[i - 1].second);
        d += " " + fmt(pts[i].first) + "," + fmt(pts[i].second);
      }
      svg += "<polyline fill=\"none\" stroke=\"" + s.color + "\" stroke-width=\"2\" " +
             (s.dash.empty() ? "" : "stroke-dasharray=\"" + s.dash + "\" ") + "stroke-opacity=\"" +
             opacity + "\" points=\"" + d + "\"/>\n";
    }
    if (s.style == PlotStyle::Points || s.style == PlotStyle::LinePoints) {
      for (const auto& [x, y] : pts) {
        svg += "<circle cx=\"" + fmt(x) + "\" cy=\"" + fmt(y) + "\" r=\"3\" fill=\"" + s.color +
               "\" fill-opacity=\"" + opacity + "\"/>\n";
      }
    }
  }
  svg += "</g>\n";
  // Legend.
  double ly = kTop + 10;
  for (const PlotSeries& s : series_) {
    if (s.label.empty()) continue;
    const double x = kRight + 16;
    if (s.style == PlotStyle::Points) {
      svg += "<circle cx=\"" + fmt(x + 14) + "\" cy=\"" + fmt(ly) + "\" r=\"4\" fill=\"" + s.color +
             "\"/>\n";
    } else {
      svg += "<line x1=\"" + fmt(x) + "\" y1=\"" + fmt(ly) + "\" x2=\"" + fmt(x + 28) + "\" y2=\"" +
             fmt(ly) + "\" stroke=\"" + s.color + "\" stroke-width=\"2\" " +
             (s.dash.empty() ? "" : "stroke-dasharray=\"" + s.dash + "\" ") + "/>\n";
    }
    svg += "<text x=\"" + fmt(x + 36) + "\" y=\"" + fmt(ly + 4) + "\">" + xmlEscape(s.label) +
           "</text>\n";
    ly += 20;
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace mrmp
