#pragma once
/// \file
/// Betweenness centrality of the vertices of a roadmap: exact and sampled Brandes.
///
/// U. Brandes, "A faster algorithm for betweenness centrality", Journal of Mathematical
/// Sociology 25(2), 2001 (exact: one shortest-path search per source, then dependencies
/// accumulated in reverse order); U. Brandes and C. Pich, "Centrality estimation in large
/// networks", Int. J. Bifurcation and Chaos 17(7), 2007 (the same sum over k random source
/// pivots, scaled by V / k: an unbiased estimate), by default with the linear scaling of
/// Geisberger, Sanders and Schultes (see SampleScaling).
///
/// Convention. A Roadmap stores each undirected edge in both directions with the same duration,
/// so the graph is undirected. For a vertex v,
///
///     raw(v) = sum over unordered pairs {s, t}, s != v != t, s != t, of sigma_st(v) / sigma_st
///
/// where sigma_st is the number of shortest paths between s and t and sigma_st(v) the number of
/// those passing through v. Each unordered pair is counted once (Brandes' sum over all sources
/// counts it from both ends; the result is halved), the endpoints of a path are excluded, and
/// pairs in different connected components contribute nothing.
///     normalised(v) = raw(v) / ((n - 1)(n - 2) / 2)     (n = number of vertices; 0 if n < 3)
/// lies in [0, 1]: the share of all other pairs whose shortest paths pass through v.
///
/// Path lengths: a roadmap with unitDurations() is unweighted (BFS, hop counts); otherwise every
/// edge e weighs Roadmap::duration(e) (Dijkstra). Durations are integers, so equal-length paths
/// are recognised exactly.
///
/// Cost: O(V E) time for exact on unweighted roadmaps (O(V E log V) weighted), O(k E) sampled;
/// memory O(V + E) shared plus O(V) per thread. Results do not depend on the thread count except
/// for the order of floating-point sums (per-thread partial sums are added in thread order), and
/// are identical for the same thread count, roadmap and seed.

#include <cstddef>
#include <cstdint>
#include <thread>
#include <vector>

#include "mrmp/roadmap.hpp"

namespace mrmp {

/// How a sampled estimate credits the vertices of a path from a pivot s to a target t.
enum class SampleScaling : std::uint8_t {
  /// Each vertex on the path gets 1 (Brandes and Pich): unbiased, but vertices near a pivot are
  /// credited with all of the pivot's paths and stand out as spikes.
  Uniform,
  /// Vertex v gets d(s, v) / d(s, t) (R. Geisberger, P. Sanders, D. Schultes, "Better
  /// approximation of betweenness centrality", ALENEX 2008): unbiased too (a pair's two ends
  /// together credit each vertex once), without the spikes around pivots.
  Linear,
};

/// How betweenness is computed.
struct BetweennessParams {
  /// Worker threads, each taking every threads-th source (0 means 1).
  unsigned threads = std::thread::hardware_concurrency();
  /// 0: exact (every vertex a source). k > 0: k distinct source pivots drawn uniformly at random;
  /// k >= numVertices() is exact.
  std::size_t samples = 0;
  /// Seed of the std::mt19937_64 that draws the pivots.
  std::uint64_t seed = 1;
  /// How a sampled estimate credits a path's vertices (exact results do not depend on it).
  SampleScaling scaling = SampleScaling::Linear;
};

/// Betweenness of every vertex, in both scales.
struct BetweennessResult {
  std::vector<double> raw;         ///< per vertex: pairs through it (unordered pairs, once)
  std::vector<double> normalised;  ///< raw / ((n - 1)(n - 2) / 2)
  std::size_t sources = 0;         ///< sources searched (numVertices() when exact)
  bool exact = true;               ///< every vertex was a source
  bool weighted = false;           ///< Dijkstra on durations (false: BFS)
  unsigned threads = 1;            ///< threads used
  double seconds = 0.0;            ///< wall time
};

/// Betweenness centrality of every vertex of `roadmap` (see the file comment for the convention).
/// Shortest-path counts of any size are handled (they are kept with an extended exponent).
BetweennessResult betweenness(const Roadmap& roadmap, const BetweennessParams& params = {});

/// Brandes' dependency sums: for every vertex v, the sum over `sources` s of delta_s(v), the
/// share of the shortest paths from s to every other vertex t that pass through v (ordered pairs
/// (s, t), v != s, t). Summed over all sources it is twice raw betweenness. With `linear`, the
/// path from s to t credits v with d(s, v) / d(s, t) instead (SampleScaling::Linear); summed
/// over all sources that is raw betweenness. `threads` as in BetweennessParams. Throws
/// std::invalid_argument for a source that is not a vertex.
std::vector<double> dependencySums(const Roadmap& roadmap, const std::vector<VertexId>& sources,
                                   unsigned threads = std::thread::hardware_concurrency(),
                                   bool linear = false);

/// (n - 1)(n - 2) / 2: the number of unordered pairs not containing a given vertex, the divisor
/// of normalised betweenness (0 for n < 3).
double betweennessPairs(std::size_t n);

/// Spearman's rank correlation of two equally long samples (average ranks for ties; 0 when either
/// is constant or the samples are shorter than 2). Throws std::invalid_argument for different
/// lengths.
double spearmanCorrelation(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace mrmp
