#pragma once
/// \file
/// A small self-contained SVG chart writer (lines, steps, markers; linear or log x axis) sized
/// for print, so reports need no plotting runtime.
///
/// Charts are laid out in points (1/72 in): the SVG's width and height are given in inches and
/// its viewBox in points, so every font size in the file is its size in print (8 pt at least).
/// The default width, 3.5 in, is one column of a two-column paper.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "mrmp/svg_text.hpp"

namespace mrmp {

/// How a data series is drawn.
enum class PlotStyle {
  Line,        ///< straight segments
  Step,        ///< horizontal-then-vertical steps (cumulative counts)
  Points,      ///< markers only
  LinePoints,  ///< segments with markers
};

/// Marker shapes, so that series of the same colour or on top of each other stay apart.
enum class Marker { None, Circle, Square, Triangle, Diamond, TriangleDown, Cross, Plus };

/// One data series of a chart.
struct PlotSeries {
  std::string label;                              ///< legend text (empty: not in the legend)
  std::string color = "#0072B2";                  ///< SVG colour
  std::string dash;                               ///< SVG stroke-dasharray in pt, empty: solid
  PlotStyle style = PlotStyle::Line;              ///< how it is drawn
  Marker marker = Marker::None;                   ///< drawn at the points (Points, LinePoints)
  double opacity = 1.0;                           ///< of strokes and markers
  double x_offset_pt = 0.0;                       ///< horizontal shift in print points
  std::size_t max_markers = 0;                    ///< Line/Step: markers at this many points
  std::vector<std::pair<double, double>> points;  ///< (x, y) in data units
};

/// A chart: axis labels, legend (under the plot), series; a title and note only when asked.
///
/// Points with a NaN or infinite coordinate (and x <= 0 on a log axis) are left out, axes have at
/// most a dozen ticks whatever the data's range, and every coordinate written is a short finite
/// number: no "nan" or "inf" reaches the SVG, and no value makes it large.
class SvgPlot {
 public:
  /// Smallest font size written, in pt.
  static constexpr double kMinFontPt = 8.0;

  /// An empty chart.
  SvgPlot(std::string title, std::string x_label, std::string y_label);

  /// Width of the figure in inches (default 3.5); the height follows from it and the legend.
  void setWidthInches(double inches) { width_in_ = inches; }
  /// Draw the title and note at the top (default: no title in the image; captions carry it).
  void setShowTitle(bool show) { show_title_ = show; }
  /// Log-scale x axis (non-positive x values are dropped).
  void setLogX(bool log_x) { log_x_ = log_x; }
  /// Fixes the y range instead of fitting it to the data.
  void setYRange(double lo, double hi) { y_range_ = std::make_pair(lo, hi); }
  /// A dashed horizontal reference line at `y`.
  void addReferenceLine(double y) { reference_y_.push_back(y); }
  /// A note printed under the title (when the title is shown).
  void setNote(std::string note) { note_ = std::move(note); }
  /// Adds a series.
  void add(PlotSeries series) { series_.push_back(std::move(series)); }
  /// Whether no series has a point that can be drawn.
  bool empty() const;
  /// The title.
  const std::string& title() const noexcept { return title_; }
  /// The note.
  const std::string& note() const noexcept { return note_; }
  /// The chart as an SVG document.
  std::string render() const;

 private:
  std::string title_;
  std::string x_label_;
  std::string y_label_;
  std::string note_;
  double width_in_ = 3.5;
  bool show_title_ = false;
  bool log_x_ = false;
  std::optional<std::pair<double, double>> y_range_;
  std::vector<double> reference_y_;
  std::vector<PlotSeries> series_;
};

/// SVG elements drawing `marker` centred at (x, y) with radius `r` (pt), in `color`.
std::string svgMarker(Marker marker, double x, double y, double r, const std::string& color,
                      double opacity);

}  // namespace mrmp
