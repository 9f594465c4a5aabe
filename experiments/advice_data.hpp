#pragma once
/// \file
/// The solver advice (analysis/advice.hpp) on MovingAI maps and on results files: the topology
/// of a map measured once, the advice's cases from a results CSV, and the report's advice
/// section.

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "mrmp/analysis/advice.hpp"
#include "mrmp/analysis/topology.hpp"
#include "mrmp/experiments/report_data.hpp"
#include "mrmp/grid_map.hpp"
#include "mrmp/roadmap.hpp"

namespace mrmp {

/// How the advice measures the topology of a MovingAI map.
struct MapAdviceOptions {
  /// Resolution of the hybrid grid roadmap whose betweenness gives the map's topology; 0 for the
  /// instance's own resolution. The default 1 measures the map's cells: the study's classes are
  /// classes of maps (it draws one heatmap per map), the classifier agrees with the study's
  /// grouping on 26 of its 27 maps at r = 1 but 25 at r = 2 and 20 at r = 4 (its random maps
  /// read as narrow there), and r = 1 costs r^2 less (all 27 maps: 15 s at r = 1, 5 min at
  /// r = 4 on 2 cores). The resolution enters the advice on its own.
  int topology_resolution = 1;
  double footprint = 0.5;   ///< side of the square robot (cells) of the roadmap measured
  TopologyParams topology;  ///< thresholds and BC settings of the topology analysis
};

/// What the advice knows of a map: its topology and its free space.
struct MapAdviceFacts {
  std::string map_name;
  TopologyReport topology;      ///< of the roadmap at `topology_resolution`
  int topology_resolution = 1;  ///< the resolution it was measured at
  double free_cells = 0.0;      ///< passable cells
};

/// The topology (hybrid grid roadmap at options.topology_resolution, or at `resolution` when
/// that is 0) and free cells of `map`.
MapAdviceFacts mapAdviceFacts(const GridMap& map, int resolution,
                              const MapAdviceOptions& options = {});

/// The advice input of `agents` agents on the map of `facts` at `resolution`.
AdviceInput gridAdviceInput(const MapAdviceFacts& facts, int agents, int resolution);

/// What the advice knows of a roadmap that is not a MovingAI map's (a problem file's PRM or
/// lattice): its topology, its free area and its equivalent resolution.
struct RoadmapAdviceFacts {
  TopologyReport topology;
  double free_area = 0.0;       ///< squared workspace units
  double resolution = 1.0;      ///< sqrt(vertices / free_area): vertices per unit length
  std::string free_area_basis;  ///< how free_area was measured
};

/// The facts of `roadmap`. `free_area` (with `basis`, how it was measured) when the caller
/// knows it (a map's passable cells, a workspace's bounds); otherwise a lattice roadmap covers
/// vertices x spacing^2 and other roadmaps (PRMs) the bounding box of their vertices' (x, y), an
/// upper bound (obstacles inside the box count as free).
RoadmapAdviceFacts roadmapAdviceFacts(const Roadmap& roadmap,
                                      std::optional<double> free_area = std::nullopt,
                                      const std::string& basis = "",
                                      const TopologyParams& params = {});

/// The advice input of `agents` agents on the roadmap of `facts`.
AdviceInput roadmapAdviceInput(const RoadmapAdviceFacts& facts, int agents);

/// Map facts computed once per (map file, measured resolution).
class MapAdviceCache {
 public:
  explicit MapAdviceCache(MapAdviceOptions options = {}) : options_(std::move(options)) {}

  /// The facts of `map` (read from `map_file`) for instances at `resolution`.
  const MapAdviceFacts& facts(const std::string& map_file, const GridMap& map, int resolution);
  /// The same, reading the map file (loadMovingAiMap: ParseError for a bad file).
  const MapAdviceFacts& facts(const std::string& map_file, int resolution);

  /// The options.
  const MapAdviceOptions& options() const noexcept { return options_; }

 private:
  int measuredAt(int resolution) const {
    return options_.topology_resolution > 0 ? options_.topology_resolution : resolution;
  }

  MapAdviceOptions options_;
  std::map<std::pair<std::string, int>, std::unique_ptr<MapAdviceFacts>> facts_;
};

/// The map file of a map name, or nullopt when it is not at hand.
using MapFileLookup = std::function<std::optional<std::string>(const std::string& map_name)>;

/// <maps_dir>/<name>.map when maps_dir is given (InputError when it is not a folder), else the
/// maps.csv that runSweep writes next to `results_file` (map_name, map_file columns), else none.
MapFileLookup mapFileLookup(const std::string& maps_dir, const std::string& results_file);

/// The cases of a results file.
struct AdviceCaseSet {
  std::vector<AdviceCase> cases;          ///< by map, resolution, scenario, agents
  std::vector<std::string> missing_maps;  ///< maps with CBS or CBSw/P rows but no map file
  std::size_t unsolved = 0;  ///< (map, r, scenario, agents) with rows that neither solved
};

/// The cases of `data`: every (map, resolution, scenario, agents) with a CBS or CBSw/P row
/// ("cbs", "cbswp", or one of their "[params]" labels) that either solved (solved and, when
/// `time_limit_s` is given, within it; the faster time when several rows solved). Maps that
/// `lookup` does not find are listed in missing_maps and left out.
AdviceCaseSet adviceCases(const ReportData& data, const MapFileLookup& lookup,
                          MapAdviceCache& cache, std::optional<double> time_limit_s = {});

/// The report's advice section, as HTML and Markdown fragments.
struct AdviceSection {
  std::string html;
  std::string markdown;
  AdviceEvaluation evaluation;
};

/// The advice section of a report on `data`: the hit rates of the flowchart (default
/// AdviceParams), the leave-one-map-out learned model and the constant policies, overall and
/// per map. nullopt when `data` lacks CBS or CBSw/P rows or no map of theirs is found.
std::optional<AdviceSection> adviceReportSection(const ReportData& data,
                                                 const MapFileLookup& lookup);

}  // namespace mrmp
