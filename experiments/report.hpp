#pragma once
/// \file
/// The study's tables and figures from a results CSV.

#include <cstddef>
#include <set>
#include <string>

namespace mrmp {

/// What writeReport reads and where it writes.
struct ReportOptions {
  std::string results;           ///< a results CSV (ours, merged shards, or the study's own)
  std::string out_dir;           ///< created when missing
  std::string maps_dir;          ///< optional folder of <map>.map files for the vertex counts
  double figure_width_in = 3.5;  ///< figure width in inches (3.5: one column of a paper)
  bool titles = false;           ///< draw titles into the figures (captions carry them otherwise)
  /// Converts each SVG figure to PDF (run as `<converter> -f pdf -o FILE.pdf FILE.svg`, looked up
  /// in PATH unless it names a path); empty for SVG only.
  std::string pdf_converter = "rsvg-convert";
  /// The scenario ids of every Table II cell (e.g. the study's 1-25; see summarize()); empty:
  /// the scenarios the rows of each map have.
  std::set<int> scenarios{};
};

/// What writeReport wrote.
struct ReportOutcome {
  std::string index;             ///< DIR/index.html
  std::size_t summary_rows = 0;  ///< rows of summary.csv
  std::size_t figures = 0;       ///< SVG files written
  std::size_t pdfs = 0;          ///< PDF files written next to them
  /// One line when the PDFs were not made (the converter is missing), else empty.
  std::string note;
};

/// Writes into `out_dir`:
/// - summary.csv (map,resolution,vertices,algorithm,min_agents,max_agents,instances_solved, see
///   summarize()) and summary.md, the same as a Table II style Markdown table; with rows of other
///   representations than grids (the roadmap columns), a roadmap column after resolution and
///   one cell per (problem, representation);
/// - figures/<map|group-name>-{runtime,success}.svg and, for every solver other than the optimal
///   one (CBS, see optimalSolver()), <name>-cost-ratio-<solver>.svg: for every map and topology
///   group the instances-solved-vs-time plot, the success rate vs. agents and the solver / CBS
///   sum-of-costs ratio on the instances both solved; each with a .pdf next to it when the
///   converter is at hand (figures and palette: report_figures.hpp); rows of other
///   representations than grids are figured per (problem, representation) instead, as
///   figures/problem-<name>-<representation>-*.svg;
/// - index.md and index.html: the sweep's settings (solvers and their parameters, time limits,
///   git revisions, hosts, seeds, edge checks, dates, instance counts: from the rows' provenance
///   columns), the summary as a table, and links to every figure and PDF.
/// - a "Solver advice" section in the index when the results have CBS and CBSw/P rows and their
///   maps are found (adviceReportSection, advice_data.hpp): hit rates of the flowchart, the
///   leave-one-map-out learned tree and the constant policies.
/// Vertex counts come from building the hybrid grid roadmap of <maps_dir>/<map>.map (footprint
/// 0.5) or, without maps_dir, of the map files listed in maps.csv next to the results file (as
/// runSweep writes it); they are left empty for maps not found. Throws InputError / ParseError
/// for an unreadable results file, an unwritable folder, a figure width outside [1, 20] inches,
/// or a converter that fails on a figure.
ReportOutcome writeReport(const ReportOptions& options);

}  // namespace mrmp
