#pragma once
/// \file
/// Topology of a roadmap from its betweenness centrality (BC): the statistics of the founding
/// study's topology flowchart and the class they lead to.
///
/// The study groups its maps into four classes by the look of their BC heatmaps: open (BC is one
/// smooth hill: low variance), no distinct features (random obstacles: BC rough but without
/// stand-out structures), narrow passages / bottlenecks with small open spaces (rooms, mazes),
/// and mixed (large open spaces joined by narrow passages: cities, game maps). Here the
/// heatmap's features are measured on the roadmap graph itself, so the same rules apply to a
/// grid at any resolution and to a PRM:
/// - high-centrality vertices: raw BC above mean + high_sd * sd. Their connected components
///   are chains (narrow passages) when elongated, (diameter + 1)^2 / size >= chain_min_elongation
///   (a straight one-vertex-wide chain of L vertices scores L, a compact blob about 4), and
///   peaks (bottlenecks between low-centrality regions) otherwise;
/// - low-centrality regions: connected components of the vertices with raw BC below
///   low_fraction * mean; their sizes in cells (vertices times the area per vertex) tell small
///   open spaces (rooms, dead ends) from large ones;
/// - the coefficient of variation of BC (sd / mean; about 0.63 on any empty grid) and its
///   roughness (mean |BC(u) - BC(v)| over edges, over the mean: how much BC jumps between
///   neighbours).
/// The classifier (classifyTopology) walks the flowchart with documented thresholds
/// (TopologyParams); its defaults agree with the study's grouping on 26 of its 27 maps at r = 1.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "mrmp/analysis/betweenness.hpp"
#include "mrmp/grid_map.hpp"
#include "mrmp/roadmap.hpp"

namespace mrmp {

/// The study's topology classes.
enum class TopologyClass : std::uint8_t {
  Open,    ///< open space: BC one smooth hill ("open")
  Random,  ///< no distinct features: randomly scattered obstacles ("random")
  Narrow,  ///< narrow passages / bottlenecks with small open spaces ("narrow")
  Mixed,   ///< large open spaces and narrow passages ("mixed")
};

/// "open", "random", "narrow" or "mixed".
std::string topologyClassName(TopologyClass c);

/// Thresholds of the statistics and of the classifier, and how BC is computed.
struct TopologyParams {
  /// High-centrality vertices: raw BC > mean + high_sd * sd.
  double high_sd = 2.0;
  /// Low-centrality vertices: raw BC < low_fraction * mean.
  double low_fraction = 0.75;
  /// Low-centrality regions of fewer vertices are not counted as regions (single vertices are
  /// the corners of a small grid, or cells in the lee of one obstacle).
  std::size_t min_region_vertices = 2;
  /// A high-centrality component is a chain when (diameter + 1)^2 / size reaches this.
  double chain_min_elongation = 8.0;
  /// A low-centrality region of at least this many cells is a large open space (800 cells is
  /// about 28 x 28; the rooms and corridors of the study's room and maze maps stay below 750).
  double large_open_space_cells = 800.0;
  /// Open: high-centrality share below this...
  double open_max_high_share = 0.01;
  /// ...and at most this many low-centrality regions (an empty grid has one: its rim).
  std::size_t open_max_low_regions = 2;
  /// Random: coefficient of variation of BC below this (empty grids 0.63, the study's random
  /// maps 0.68 to 0.91, its room and maze maps 1.07 and above)...
  double random_max_cv = 1.05;
  /// ...and roughness at least this (random maps 0.28 and above; a maze of one-cell corridors is
  /// a tree, whose BC changes smoothly: below 0.15).
  double random_min_roughness = 0.2;
  /// BC is exact up to this many vertices, sampled above (see betweennessFor).
  std::size_t exact_max_vertices = 5000;
  /// Pivots of the sampled BC.
  std::size_t samples = 512;
  /// Seed of the pivots.
  std::uint64_t seed = 1;
  /// Threads of the BC computation.
  unsigned threads = std::thread::hardware_concurrency();
};

/// What is known of the space the roadmap covers.
struct RoadmapSpace {
  /// Workspace area (in cells, or squared distance units) per vertex: 1 / r^2 for the hybrid
  /// grid roadmap at resolution r; for a PRM, the free area over the vertex count.
  double area_per_vertex = 1.0;
  /// Passable share of a map's cells, when the roadmap comes from a map.
  std::optional<double> free_fraction;
};

/// The space of the hybrid grid roadmap of `map` at `resolution`.
RoadmapSpace gridSpace(const GridMap& map, int resolution);

/// The statistics of the topology flowchart: plain numbers (a recommender's features).
struct TopologyStats {
  std::size_t vertices = 0;             ///< roadmap vertices
  std::size_t edges = 0;                ///< undirected edges
  bool exact = true;                    ///< BC exact (false: sampled)
  std::size_t sources = 0;              ///< BC sources searched
  double area_per_vertex = 1.0;         ///< cells per vertex (RoadmapSpace)
  std::optional<double> free_fraction;  ///< passable share of the map's cells, if known

  double bc_mean = 0.0;           ///< mean raw BC
  double bc_variance = 0.0;       ///< variance of raw BC
  double bc_max = 0.0;            ///< largest raw BC
  double bc_norm_mean = 0.0;      ///< mean normalised BC
  double bc_norm_variance = 0.0;  ///< variance of normalised BC
  double bc_norm_max = 0.0;       ///< largest normalised BC (share of pairs through one vertex)
  double bc_cv = 0.0;             ///< sd / mean of BC (0 when the mean is 0)
  double roughness = 0.0;         ///< mean |BC(u) - BC(v)| over edges / mean BC

  double high_threshold = 0.0;        ///< raw BC above which a vertex is high-centrality
  std::size_t high_vertices = 0;      ///< high-centrality vertices
  double high_share = 0.0;            ///< high_vertices / vertices
  std::size_t high_components = 0;    ///< connected components of high-centrality vertices
  std::size_t high_chains = 0;        ///< elongated components: narrow passages
  std::size_t high_peaks = 0;         ///< compact components: bottlenecks, isolated peaks
  double high_chain_share = 0.0;      ///< share of high-centrality vertices in chains
  double high_mean_elongation = 0.0;  ///< size-weighted mean (diameter + 1)^2 / size
  std::size_t high_largest = 0;       ///< vertices of the largest high-centrality component

  double low_threshold = 0.0;             ///< raw BC below which a vertex is low-centrality
  std::size_t low_vertices = 0;           ///< low-centrality vertices
  double low_share = 0.0;                 ///< low_vertices / vertices
  std::size_t low_regions = 0;            ///< regions of at least min_region_vertices
  std::size_t large_low_regions = 0;      ///< regions of at least large_open_space_cells
  double largest_low_region_cells = 0.0;  ///< area of the largest region (cells)
  double median_low_region_cells = 0.0;   ///< median region area (cells)
  double large_low_share = 0.0;           ///< share of all vertices in large regions
};

/// Statistics, class, and the flowchart's path to the class.
struct TopologyReport {
  TopologyStats stats;
  TopologyClass topology_class = TopologyClass::Open;
  std::vector<std::string> evidence;  ///< one line per flowchart decision, in order
};

/// How topology analysis computes BC on `roadmap`: exact up to params.exact_max_vertices
/// vertices, else params.samples pivots (linear scaling), with params' seed and threads.
BetweennessParams betweennessFor(const Roadmap& roadmap, const TopologyParams& params);

/// The statistics of `roadmap` with betweenness `bc` (computed on it). Throws
/// std::invalid_argument when bc has another vertex count.
TopologyStats topologyStats(const Roadmap& roadmap, const BetweennessResult& bc,
                            const TopologyParams& params = {}, const RoadmapSpace& space = {});

/// Walks the flowchart: open if the high-centrality share is below open_max_high_share and there
/// are at most open_max_low_regions low-centrality regions; else random if bc_cv is below
/// random_max_cv and roughness at least random_min_roughness; else mixed if the largest
/// low-centrality region has at least large_open_space_cells cells; else narrow. Appends one
/// line per decision to `evidence` when given.
TopologyClass classifyTopology(const TopologyStats& stats, const TopologyParams& params = {},
                               std::vector<std::string>* evidence = nullptr);

/// BC (betweennessFor), statistics and class of `roadmap`. An empty roadmap is open.
TopologyReport analyseTopology(const Roadmap& roadmap, const TopologyParams& params = {},
                               const RoadmapSpace& space = {});

/// The same from betweenness already computed on `roadmap`.
TopologyReport analyseTopology(const Roadmap& roadmap, const BetweennessResult& bc,
                               const TopologyParams& params = {}, const RoadmapSpace& space = {});

}  // namespace mrmp
