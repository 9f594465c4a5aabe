#pragma once
/// \file
/// The study's tables and figures from a results CSV.

#include <cstddef>
#include <string>

namespace mrmp {

/// What writeReport reads and where it writes.
struct ReportOptions {
  std::string results;   ///< a results CSV (ours, merged shards, or the study's own)
  std::string out_dir;   ///< created when missing
  std::string maps_dir;  ///< optional folder of <map>.map files for the vertex counts
};

/// What writeReport wrote.
struct ReportOutcome {
  std::string index;             ///< DIR/index.html
  std::size_t summary_rows = 0;  ///< rows of summary.csv
  std::size_t figures = 0;       ///< SVG files written
};

/// Writes into `out_dir`:
/// - summary.csv (map,resolution,vertices,algorithm,min_agents,max_agents,instances_solved, see
///   summarize()) and summary.md, the same as a Table II style Markdown table;
/// - figures/<map|group-name>-{runtime,success,cost-ratio}.svg: for every map and topology group
///   the instances-solved-vs-time plot, the success rate vs. agents and the CBSw/P / CBS
///   sum-of-costs ratio (when both solvers are present);
/// - index.md and index.html linking all of them.
/// Vertex counts come from building the hybrid grid roadmap of <maps_dir>/<map>.map (footprint
/// 0.5) or, without maps_dir, of the map files listed in maps.csv next to the results file (as
/// runSweep writes it); they are left empty for maps not found. Throws InputError / ParseError
/// for an unreadable results file or an unwritable folder.
ReportOutcome writeReport(const ReportOptions& options);

}  // namespace mrmp
