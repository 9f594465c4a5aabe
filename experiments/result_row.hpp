#pragma once
/// \file
/// One row of a sweep's results.csv: the study's nine columns, then our statistics and
/// provenance.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mrmp/experiments/csv_table.hpp"

namespace mrmp {

/// Statuses of a row beyond the solver's own (solved, timeout, infeasible, exhausted,
/// node_limit, interrupted).
namespace row_status {
inline constexpr const char* kError = "error";                ///< the instance could not be built
inline constexpr const char* kCrash = "crash";                ///< the child died of a signal
inline constexpr const char* kKilled = "killed";              ///< overran its time limit: killed
inline constexpr const char* kOutOfMemory = "out_of_memory";  ///< hit its memory limit
}  // namespace row_status

/// One instance's outcome, as written to results.csv.
struct ResultRow {
  std::string map_name;  ///< map file stem
  int resolution = 1;
  int scenario = 1;
  std::string algorithm;  ///< solver registry name
  int agents = 0;
  double time_s = 0.0;                 ///< solver runtime (wall time of the child if it died)
  std::optional<double> cost;          ///< sum of costs in cell units (soc_steps / r)
  std::uint64_t evaluated_nodes = 0;   ///< high-level nodes expanded
  std::uint64_t total_nodes = 0;       ///< high-level nodes generated
  std::string status;                  ///< toString(SolveStatus) or a row_status
  std::optional<long long> soc_steps;  ///< sum of costs in timesteps
  std::optional<long long> makespan;   ///< timesteps
  std::uint64_t ll_searches = 0;
  std::uint64_t ll_expanded = 0;
  std::uint64_t ll_generated = 0;
  double low_level_s = 0.0;
  double conflicts_s = 0.0;
  double peak_rss_mb = 0.0;   ///< the instance process's peak resident set
  std::optional<bool> valid;  ///< validateSolution's verdict, for solved instances
  std::string params;         ///< "k=v;k=v"
  std::uint64_t seed = 1;
  double time_limit = 0.0;  ///< seconds
  std::string edge_check;   ///< midpoint or swept
  std::string git_revision;
  std::string host;
  std::string timestamp;  ///< UTC, ISO 8601
  /// The representation: grid, prm, prm_star or lattice (rows of older files: grid).
  std::string roadmap = "grid";
  /// Its parameters, "resolution=R" or "vertices=V;k=K;seed=S" (RoadmapVariant::paramsText);
  /// rows of older files: "resolution=<resolution>".
  std::string roadmap_params;
  std::optional<std::uint64_t> roadmap_vertices;  ///< the roadmaps' vertices (all robot types)
  std::optional<std::uint64_t> roadmap_edges;     ///< the roadmaps' edges (all robot types)
  std::optional<double> roadmap_s;  ///< seconds to build the roadmaps (once per setting)
  /// Seconds to build the conflict table the instance used: for robot problems built once per
  /// (problem, representation) and shared by its instances; for grids the instance's own.
  std::optional<double> conflict_table_s;

  /// Whether the instance was solved.
  bool solved() const noexcept { return status == "solved"; }
};

/// The column names, in file order: map_name, resolution, scenario, algorithm, agents, time,
/// cost, evaluated_nodes, total_nodes, status, soc_steps, makespan, ll_searches, ll_expanded,
/// ll_generated, low_level_s, conflicts_s, peak_rss_mb, valid, params, seed, time_limit,
/// edge_check, git_revision, host, timestamp, roadmap, roadmap_params, roadmap_vertices,
/// roadmap_edges, roadmap_s, conflict_table_s.
const std::vector<std::string>& resultColumns();

/// The columns of results files written before the representation columns: resultColumns()
/// up to timestamp (a prefix of it). Such files still load (rows of grid sweeps).
const std::vector<std::string>& gridResultColumns();

/// Whether `header` is resultColumns() or gridResultColumns().
bool isResultsHeader(const std::vector<std::string>& header);

/// The fields of the representation columns for a row of an older file (grid at `resolution`):
/// grid, resolution=R and empty counts and times.
std::vector<std::string> gridRepresentationFields(const std::string& resolution);

/// The row's fields, in resultColumns() order (empty fields for absent values).
std::vector<std::string> toFields(const ResultRow& row);

/// Whether a row may have `status`: a solver's (solved, timeout, infeasible, exhausted,
/// node_limit, interrupted) or a row_status.
bool isKnownStatus(const std::string& status);
/// Every status a row may have, in a fixed order: the solver statuses (solved, timeout,
/// infeasible, exhausted, node_limit, interrupted), then the row_status values (error, crash,
/// killed, out_of_memory).
const std::vector<std::string>& knownStatuses();

/// Why `value` is not a valid field of results column `column`, or empty when it is (and for
/// columns resultColumns() does not have). Numbers are plain decimal text, finite and
/// non-negative; resolution, scenario and agents are whole numbers >= 1; cost, soc_steps,
/// makespan and valid may be empty, and so may time (the study's files are read as 0); status
/// is known (isKnownStatus); valid and edge_check may be empty, else true or false, and
/// midpoint or swept.
std::string resultFieldError(const std::string& column, const std::string& value);

/// The row of `fields` (resultColumns() order, or gridResultColumns() for rows of older files:
/// a grid representation at the row's resolution). Throws InputError for a bad field count or a
/// field resultFieldError rejects, naming the column.
ResultRow rowFromFields(const std::vector<std::string>& fields);

/// Checks every field of `table` whose column resultColumns() has (the study's nine columns and
/// ours; others pass) with resultFieldError. Throws ParseError naming the table's file, the line
/// and the column of the first bad field.
void checkResultTable(const CsvTable& table);

/// The series key of `row` (see Series::key).
std::string rowSeriesKey(const ResultRow& row);

}  // namespace mrmp
