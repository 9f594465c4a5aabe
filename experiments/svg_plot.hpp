#pragma once
/// \file
/// A small self-contained SVG chart writer (lines, steps, points; linear or log x axis), so
/// reports need no plotting runtime.

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace mrmp {

/// How a data series is drawn.
enum class PlotStyle {
  Line,        ///< straight segments
  Step,        ///< horizontal-then-vertical steps (cumulative counts)
  Points,      ///< markers only
  LinePoints,  ///< segments with markers
};

/// One data series of a chart.
struct PlotSeries {
  std::string label;                              ///< legend text (empty: not in the legend)
  std::string color = "#1f77b4";                  ///< SVG colour
  std::string dash;                               ///< SVG stroke-dasharray, empty for solid
  PlotStyle style = PlotStyle::Line;              ///< how it is drawn
  double opacity = 1.0;                           ///< of strokes and markers
  std::vector<std::pair<double, double>> points;  ///< (x, y) in data units
};

/// A chart: title, axis labels, legend, series.
///
/// Points with a NaN or infinite coordinate (and x <= 0 on a log axis) are left out, axes have at
/// most a dozen ticks whatever the data's range, and every coordinate written is a short finite
/// number: no "nan" or "inf" reaches the SVG, and no value makes it large.
class SvgPlot {
 public:
  /// An empty chart.
  SvgPlot(std::string title, std::string x_label, std::string y_label);

  /// Log-scale x axis (non-positive x values are dropped).
  void setLogX(bool log_x) { log_x_ = log_x; }
  /// Fixes the y range instead of fitting it to the data.
  void setYRange(double lo, double hi) { y_range_ = std::make_pair(lo, hi); }
  /// A dashed horizontal reference line at `y`.
  void addReferenceLine(double y) { reference_y_.push_back(y); }
  /// A note printed under the title.
  void setNote(std::string note) { note_ = std::move(note); }
  /// Adds a series.
  void add(PlotSeries series) { series_.push_back(std::move(series)); }
  /// Whether no series has a point that can be drawn.
  bool empty() const;
  /// The chart as an SVG document.
  std::string render() const;

 private:
  std::string title_;
  std::string x_label_;
  std::string y_label_;
  std::string note_;
  bool log_x_ = false;
  std::optional<std::pair<double, double>> y_range_;
  std::vector<double> reference_y_;
  std::vector<PlotSeries> series_;
};

/// `text` with &, <, >, " escaped for XML.
std::string xmlEscape(const std::string& text);

}  // namespace mrmp
