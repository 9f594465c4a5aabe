#pragma once
/// \file
/// A results CSV as the report sees it, and its Table II style summary.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace mrmp {

/// One instance row of a results file.
struct ReportRecord {
  std::string map;
  int resolution = 1;
  std::string unit;    ///< the scenario id (with "#seed" when the file has several seeds)
  std::string solver;  ///< solver label (see ReportData::solvers)
  int agents = 0;
  bool solved = false;  ///< solved, with a solution not found invalid
  double time_s = 0.0;
  std::optional<double> cost;  ///< sum of costs in cell units, when solved
  int scenario = 0;            ///< the scenario column
  std::string status;          ///< the status column ("solved" or empty in the study's files)
  std::uint64_t evaluated_nodes = 0;
  std::uint64_t total_nodes = 0;
  std::optional<long long> makespan;   ///< timesteps, when the file has it
  std::optional<double> peak_rss_mb;   ///< when the file has it
  std::string params;                  ///< "k=v;k=v" (empty when not recorded)
  std::string seed;                    ///< empty when not recorded
  std::optional<double> time_limit_s;  ///< when recorded
  /// The representation when not a grid roadmap: "prm vertices=100;k=10;seed=1" (the roadmap
  /// and roadmap_params columns); empty for grid roadmaps and files without the columns.
  std::string roadmap;
  std::string roadmap_order;  ///< sorts representations: kind, then parameters by value
  std::optional<std::size_t> roadmap_vertices;  ///< the roadmap_vertices column, when given
};

/// The sweep's settings, gathered from the provenance columns of its rows (result_row.hpp); every
/// set is empty for the study's files, which do not record them.
struct ReportSettings {
  std::map<std::string, std::set<std::string>> params;  ///< solver label -> its "k=v;k=v" sets
  std::set<double> time_limits_s;
  std::set<std::string> git_revisions;
  std::set<std::string> hosts;
  std::set<std::string> seeds;
  std::set<std::string> edge_checks;
  std::string first_timestamp;  ///< earliest row timestamp (ISO 8601 sorts as text)
  std::string last_timestamp;
};

/// The rows of a results file.
struct ReportData {
  std::string source;         ///< the CSV file
  bool study_format = false;  ///< no status column: the study's own data (only solved rows)
  std::vector<ReportRecord> records;
  /// Solver labels: the canonical algorithm name (cbs, cbswp...), with "[params]" appended when
  /// one algorithm ran with several parameter sets (of `auto` rows, the params without the
  /// chosen solver, see sweep_config.hpp); cbs and cbswp first, then by name.
  std::vector<std::string> solvers;
  std::size_t invalid = 0;  ///< solved rows with valid=false (counted as not solved)
  ReportSettings settings;  ///< from the provenance columns
};

/// Lower-case `name`; in the study's format "pbs" (its name for CBSw/P) becomes "cbswp". Our
/// own results keep their registry names (where pbs is depth-first Priority-Based Search).
std::string canonicalAlgorithm(const std::string& name, bool study_format);

/// How figures and tables name a solver label: cbs -> CBS, cbswp -> CBSw/P, pbs -> PBS,
/// pp -> PP; other labels unchanged.
std::string solverDisplayName(const std::string& label);

/// Reads a results CSV with at least the study's nine columns (map_name, resolution, scenario,
/// algorithm, agents, time, cost, evaluated_nodes, total_nodes). A row is solved when its status
/// is solved and valid is not false (files with a status column) or when it has a cost (the
/// study's files). Throws ParseError naming the file, line and column for a missing column or a
/// value checkResultTable rejects (NaN, infinite or negative times and costs, agents that are not
/// whole numbers >= 1, a resolution < 1, an unknown status...).
ReportData loadReportData(const std::string& path);

/// One line of the summary: a (map, resolution, solver) of Table II.
struct SummaryRow {
  std::string map;
  int resolution = 1;
  std::string roadmap;  ///< the representation (ReportRecord::roadmap), empty for grids
  std::optional<std::size_t> vertices;  ///< roadmap vertices, when the map is at hand
  std::string algorithm;                ///< solver label
  int min_agents = 0;  ///< smallest over the scenarios present of the largest count solved
  int max_agents = 0;  ///< largest count solved in any scenario
  std::size_t instances_solved = 0;
};

/// Roadmap vertex count of (map, resolution), or nullopt when unknown.
using VertexCount = std::function<std::optional<std::size_t>(const std::string&, int)>;

/// The maps of `data` in the study's group order (empty, random, narrow, cities, games,
/// other), by name within a group.
std::vector<std::string> orderedMaps(const ReportData& data);

/// The summary of every (map, resolution) with rows - (problem, representation) for rows of
/// other roadmaps than grids, after the map's grid rows, whose vertices are the largest
/// roadmap_vertices of their rows - for every solver (in the study's format,
/// where only solved instances have rows, every map at every resolution of the file). Each
/// cell's minimum and maximum run over the map's scenarios: `scenarios` when given (e.g. the
/// study's 1-25), else every scenario any row of the map has, at any resolution and for any
/// solver. A scenario without a solved row of a solver at that resolution counts 0 (the study's
/// files list only solved instances, so a scenario no solver solved at r = 4 has no row there).
/// With several seeds, each scenario counts once per seed the map's rows have; rows of
/// scenarios outside `scenarios` are left out.
std::vector<SummaryRow> summarize(const ReportData& data, const VertexCount& vertices,
                                  const std::set<int>& scenarios = {});

/// Scenario ids from text such as "1-25" or "1,3,5-9" (ids 1 to 1000000). Throws InputError
/// naming the text otherwise.
std::set<int> parseScenarioSet(const std::string& text);

}  // namespace mrmp
