#pragma once
/// \file
/// The study's figures for a set of instances (one map or one topology group), sized for print.
///
/// Every figure of a report draws a solver in the same colour and with the same marker, from a
/// fixed palette (Okabe and Ito's colour-blind safe colours) keyed by the solver's place in the
/// report's solver order (ReportData::solvers: cbs, cbswp, then by name), with the registry's
/// solvers in fixed places whatever else is present:
///
/// | place | colour | marker | solver |
/// |---|---|---|---|
/// | 0 | blue #0072B2 | circle | cbs |
/// | 1 | vermillion #D55E00 | square | cbswp |
/// | 2 | bluish green #009E73 | triangle | pbs |
/// | 3 | reddish purple #CC79A7 | diamond | pp |
/// | 4, 5, 6 | orange #E69F00, sky blue #56B4E9, black #000000 | triangle down, cross, plus | other
/// labels (e.g. cbs[params]), in order |
///
/// Later labels cycle through the colours with the next marker. Resolutions are told apart by
/// the line's dash (r index 0 solid, then dashed, dotted, dash-dot). Series that would lie on
/// top of each other are shifted sideways by a point or two and carry their solver's marker.

#include <map>
#include <string>
#include <vector>

#include "mrmp/experiments/report_data.hpp"
#include "mrmp/experiments/svg_plot.hpp"

namespace mrmp {

/// Size and title of every figure of a report.
struct FigureOptions {
  double width_in = 3.5;  ///< figure width in inches (a paper column)
  bool titles = false;    ///< draw the title in the image (captions carry it otherwise)
};

/// A solver's colour and marker.
struct SolverStyle {
  std::string color;
  Marker marker = Marker::Circle;
};

/// The style of every label of `solvers` (see the palette above).
std::map<std::string, SolverStyle> solverStyles(const std::vector<std::string>& solvers);

/// The optimal solver among `solvers`: "cbs", else the first "cbs[...]" label; empty when there
/// is none.
std::string optimalSolver(const std::vector<std::string>& solvers);

/// Instances solved within a time (x: time, log scale; y: instances solved), one line per
/// solver and resolution.
SvgPlot runtimePlot(const std::vector<const ReportRecord*>& records,
                    const std::vector<std::string>& solvers,
                    const std::map<std::string, SolverStyle>& styles, const std::string& title,
                    const FigureOptions& options);

/// Success rate vs. agents: per solver and resolution, the fraction of the scenarios present
/// (per map) that solved k agents.
SvgPlot successPlot(const std::vector<const ReportRecord*>& records,
                    const std::vector<std::string>& solvers,
                    const std::map<std::string, SolverStyle>& styles, const std::string& title,
                    const FigureOptions& options);

/// `solver` / `optimal` sum-of-costs ratio on the instances both solved, per agent count: one
/// point per instance and the mean per resolution. Empty when they share no solved instance.
SvgPlot costRatioPlot(const std::vector<const ReportRecord*>& records, const std::string& solver,
                      const std::string& optimal, const std::map<std::string, SolverStyle>& styles,
                      const std::string& title, const FigureOptions& options);

}  // namespace mrmp
