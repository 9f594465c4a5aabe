#include "mrmp/analysis/betweenness.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/betweenness_centrality.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "mrmp/envs/map_generator.hpp"
#include "mrmp/envs/movingai.hpp"
#include "mrmp/roadmaps/hybrid_grid_roadmap.hpp"
#include "test_support.hpp"

namespace mrmp {
namespace {

struct Edge {
  VertexId u, v;
  Timestep duration;
};

/// A roadmap on n vertices (placed on a line; positions do not matter here) with these edges.
Roadmap makeRoadmap(std::size_t n, const std::vector<Edge>& edges) {
  RoadmapBuilder b(ConfigSpace::R2);
  for (std::size_t i = 0; i < n; ++i) {
    const double c[2] = {double(i), 0.0};
    b.addVertex(c);
  }
  for (const Edge& e : edges) b.addEdge(e.u, e.v, e.duration);
  return std::move(b).build();
}

/// The undirected edges of a roadmap, each once.
std::vector<Edge> edgesOf(const Roadmap& rm) {
  std::vector<Edge> out;
  for (EdgeId e = 0; e < rm.numEdges(); ++e) {
    if (rm.source(e) < rm.target(e)) out.push_back({rm.source(e), rm.target(e), rm.duration(e)});
  }
  return out;
}

/// The same graph with every edge's duration drawn from 1..3.
Roadmap withRandomDurations(const Roadmap& rm, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Edge> edges = edgesOf(rm);
  for (Edge& e : edges) e.duration = Timestep(1 + rng() % 3);
  return makeRoadmap(rm.numVertices(), edges);
}

/// Independent oracle: all-pairs distances (Floyd-Warshall) and shortest-path counts, then
/// sum over unordered pairs {s, t} of sigma_sv sigma_vt / sigma_st where d(s,v) + d(v,t) = d(s,t).
std::vector<double> bruteForce(const Roadmap& rm) {
  const std::size_t n = rm.numVertices();
  const std::int64_t inf = std::numeric_limits<std::int64_t>::max() / 4;
  std::vector<std::int64_t> d(n * n, inf);
  for (std::size_t v = 0; v < n; ++v) d[v * n + v] = 0;
  for (EdgeId e = 0; e < rm.numEdges(); ++e) {
    auto& x = d[rm.source(e) * n + rm.target(e)];
    x = std::min<std::int64_t>(x, rm.duration(e));
  }
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < n; ++j) {
        d[i * n + j] = std::min(d[i * n + j], d[i * n + k] + d[k * n + j]);
      }
    }
  }
  // sigma[s][t]: vertices in order of distance from s; a path's last edge enters t.
  std::vector<double> sigma(n * n, 0.0);
  for (std::size_t s = 0; s < n; ++s) {
    std::vector<std::size_t> byDist(n);
    for (std::size_t i = 0; i < n; ++i) byDist[i] = i;
    std::sort(byDist.begin(), byDist.end(),
              [&](std::size_t a, std::size_t b) { return d[s * n + a] < d[s * n + b]; });
    sigma[s * n + s] = 1;
    for (std::size_t t : byDist) {
      if (t == s || d[s * n + t] >= inf) continue;
      for (EdgeId e = rm.edgesBegin(VertexId(t)); e < rm.edgesEnd(VertexId(t)); ++e) {
        const std::size_t u = rm.target(e);
        if (d[s * n + u] + rm.duration(e) == d[s * n + t]) sigma[s * n + t] += sigma[s * n + u];
      }
    }
  }
  std::vector<double> bc(n, 0.0);
  for (std::size_t s = 0; s < n; ++s) {
    for (std::size_t t = s + 1; t < n; ++t) {
      if (d[s * n + t] >= inf) continue;
      for (std::size_t v = 0; v < n; ++v) {
        if (v == s || v == t) continue;
        if (d[s * n + v] + d[v * n + t] == d[s * n + t]) {
          bc[v] += sigma[s * n + v] * sigma[v * n + t] / sigma[s * n + t];
        }
      }
    }
  }
  return bc;
}

/// Boost Graph's Brandes. For undirected graphs Boost 1.74 halves the sum over sources, so its
/// values are ours (a 3-vertex path gives 1 for the middle vertex; checked below).
std::vector<double> boostBetweenness(const Roadmap& rm) {
  using Graph =
      boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                            boost::property<boost::edge_weight_t, int>>;
  Graph g(rm.numVertices());
  for (const Edge& e : edgesOf(rm)) boost::add_edge(e.u, e.v, int(e.duration), g);
  std::vector<double> c(rm.numVertices(), 0.0);
  auto cmap = boost::make_iterator_property_map(c.begin(), boost::get(boost::vertex_index, g));
  if (rm.unitDurations()) {
    boost::brandes_betweenness_centrality(g, cmap);
  } else {
    boost::brandes_betweenness_centrality(
        g, boost::centrality_map(cmap).weight_map(boost::get(boost::edge_weight, g)));
  }
  return c;
}

void expectNearAll(const std::vector<double>& actual, const std::vector<double>& expected,
                   const std::string& what) {
  ASSERT_EQ(actual.size(), expected.size()) << what;
  for (std::size_t v = 0; v < actual.size(); ++v) {
    EXPECT_NEAR(actual[v], expected[v], 1e-9 * std::max(1.0, std::abs(expected[v])))
        << what << ": vertex " << v;
  }
}

/// Exact BC (on 1 and 3 threads) against the brute-force oracle and Boost.
void checkAgainstOracles(const Roadmap& rm, const std::string& what) {
  const std::vector<double> oracle = bruteForce(rm);
  const std::vector<double> boost = boostBetweenness(rm);
  expectNearAll(boost, oracle, what + " (boost vs brute force)");
  for (unsigned threads : {1u, 3u}) {
    const BetweennessResult r = betweenness(rm, {threads, 0, 1});
    EXPECT_TRUE(r.exact);
    EXPECT_EQ(r.weighted, !rm.unitDurations());
    EXPECT_EQ(r.sources, rm.numVertices());
    expectNearAll(r.raw, oracle, what + " threads " + std::to_string(threads));
    const double pairs = betweennessPairs(rm.numVertices());
    for (std::size_t v = 0; v < rm.numVertices(); ++v) {
      EXPECT_NEAR(r.normalised[v], pairs > 0 ? oracle[v] / pairs : 0.0, 1e-12) << what;
    }
  }
}

Roadmap path(std::size_t n) {
  std::vector<Edge> e;
  for (VertexId i = 0; i + 1 < n; ++i) e.push_back({i, i + 1, 1});
  return makeRoadmap(n, e);
}

Roadmap star(std::size_t leaves) {
  std::vector<Edge> e;
  for (VertexId i = 1; i <= leaves; ++i) e.push_back({0, i, 1});
  return makeRoadmap(leaves + 1, e);
}

Roadmap cycle(std::size_t n) {
  std::vector<Edge> e;
  for (VertexId i = 0; i < n; ++i) e.push_back({i, VertexId((i + 1) % n), 1});
  return makeRoadmap(n, e);
}

Roadmap grid(int w, int h) {
  std::vector<Edge> e;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const VertexId v = VertexId(y * w + x);
      if (x + 1 < w) e.push_back({v, v + 1, 1});
      if (y + 1 < h) e.push_back({v, VertexId(v + w), 1});
    }
  }
  return makeRoadmap(std::size_t(w * h), e);
}

/// Two k-cliques joined by a bridge between vertex 0 and vertex k.
Roadmap barbell(VertexId k) {
  std::vector<Edge> e;
  for (VertexId c = 0; c < 2; ++c) {
    for (VertexId i = 0; i < k; ++i) {
      for (VertexId j = i + 1; j < k; ++j) e.push_back({c * k + i, c * k + j, 1});
    }
  }
  e.push_back({0, k, 1});
  return makeRoadmap(2 * k, e);
}

Roadmap mapRoadmap(const GridMap& map, int r) {
  HybridGridParams p;
  p.resolution = r;
  return *buildHybridGridRoadmap(map, p).roadmap;
}

TEST(Betweenness, BoostHalvesUndirectedSums) {
  // The convention the Boost comparison relies on.
  const std::vector<double> c = boostBetweenness(path(3));
  EXPECT_DOUBLE_EQ(c[1], 1.0);
}

TEST(Betweenness, ClosedFormsOnPathAndStar) {
  const BetweennessResult p = betweenness(path(7));
  for (std::size_t i = 0; i < 7; ++i) EXPECT_DOUBLE_EQ(p.raw[i], double(i * (6 - i))) << i;
  const BetweennessResult s = betweenness(star(6));
  EXPECT_DOUBLE_EQ(s.raw[0], 15.0);  // every pair of the 6 leaves
  EXPECT_DOUBLE_EQ(s.normalised[0], 1.0);
  for (std::size_t i = 1; i <= 6; ++i) EXPECT_DOUBLE_EQ(s.raw[i], 0.0);
}

TEST(Betweenness, HandMadeGraphsMatchOracles) {
  checkAgainstOracles(path(9), "path 9");
  checkAgainstOracles(star(7), "star 7");
  checkAgainstOracles(cycle(9), "cycle 9");
  checkAgainstOracles(cycle(10), "cycle 10");
  checkAgainstOracles(grid(5, 4), "grid 5x4");
  checkAgainstOracles(barbell(5), "two 5-cliques and a bridge");
  // The bridge's ends carry every pair across it: 4 * 5 pairs each (5 * 5 - 1 across, minus
  // the pairs they are an end of).
  const BetweennessResult b = betweenness(barbell(5));
  EXPECT_DOUBLE_EQ(b.raw[0], 4.0 * 5.0);
  EXPECT_DOUBLE_EQ(b.raw[5], 4.0 * 5.0);
}

TEST(Betweenness, WeightedHandMadeGraphsMatchOracles) {
  checkAgainstOracles(withRandomDurations(cycle(11), 3), "weighted cycle 11");
  checkAgainstOracles(withRandomDurations(grid(6, 5), 4), "weighted grid 6x5");
  checkAgainstOracles(withRandomDurations(barbell(4), 5), "weighted barbell");
  // A triangle whose long side equals the detour: both routes are shortest.
  const Roadmap tri = makeRoadmap(3, {{0, 1, 1}, {1, 2, 1}, {0, 2, 2}});
  const BetweennessResult t = betweenness(tri);
  EXPECT_TRUE(t.weighted);
  EXPECT_DOUBLE_EQ(t.raw[1], 0.5);
}

TEST(Betweenness, SmallMapsMatchOracles) {
  const auto data = testing::dataDir();
  for (const char* name : {"open-4x4.map", "corridor-1x6.map", "twocells.map", "blocked.map"}) {
    const GridMap map = loadMovingAiMap((data / name).string());
    checkAgainstOracles(mapRoadmap(map, 1), std::string(name) + " r=1");
    checkAgainstOracles(mapRoadmap(map, 2), std::string(name) + " r=2");
  }
  MapGenParams p;
  p.width = 12;
  p.height = 10;
  for (MapKind kind : {MapKind::Random, MapKind::Room, MapKind::Maze}) {
    p.kind = kind;
    p.room_size = 3;
    p.seed = 7;
    const Roadmap rm = mapRoadmap(generateMap(p), 1);
    checkAgainstOracles(rm, mapKindName(kind));
    checkAgainstOracles(withRandomDurations(rm, 9), "weighted " + mapKindName(kind));
  }
}

TEST(Betweenness, DisconnectedAndTinyRoadmaps) {
  // Two paths of 3: pairs across components contribute nothing.
  const Roadmap two = makeRoadmap(6, {{0, 1, 1}, {1, 2, 1}, {3, 4, 1}, {4, 5, 1}});
  checkAgainstOracles(two, "two components");
  EXPECT_DOUBLE_EQ(betweenness(two).raw[1], 1.0);
  EXPECT_DOUBLE_EQ(betweenness(two).normalised[1], 1.0 / 10.0);
  EXPECT_TRUE(betweenness(Roadmap{}).raw.empty());
  const BetweennessResult one = betweenness(makeRoadmap(2, {{0, 1, 1}}));
  EXPECT_EQ(one.raw, std::vector<double>(2, 0.0));
  EXPECT_EQ(one.normalised, std::vector<double>(2, 0.0));
  EXPECT_DOUBLE_EQ(betweennessPairs(2), 0.0);
  EXPECT_DOUBLE_EQ(betweennessPairs(5), 6.0);
}

/// k diamonds in series: a_i - {b_i, c_i} - a_{i+1}; 2^k shortest paths end to end.
Roadmap diamonds(VertexId k, Timestep duration) {
  std::vector<Edge> e;
  for (VertexId i = 0; i < k; ++i) {
    const VertexId a = 3 * i, b = a + 1, c = a + 2, next = a + 3;
    e.push_back({a, b, duration});
    e.push_back({a, c, duration});
    e.push_back({b, next, duration});
    e.push_back({c, next, duration});
  }
  return makeRoadmap(3 * k + 1, e);
}

TEST(Betweenness, PathCountsBeyondDoubleRange) {
  // 2^1100 paths (about 1e331) overflow a double; the counts are redone in long double.
  const VertexId k = 1100;
  const std::size_t n = 3 * k + 1;
  for (Timestep duration : {1, 2}) {
    const BetweennessResult r = betweenness(diamonds(k, duration), {2, 0, 1});
    EXPECT_EQ(r.weighted, duration != 1);
    for (VertexId i = 1; i < k; i += 137) {
      // a_i is a cut vertex with 3i vertices before it; it also shares the pairs {b, c} of its
      // two diamonds with the diamonds' other ends.
      const double left = 3.0 * i, right = double(n) - left - 1;
      EXPECT_NEAR(r.raw[3 * i], left * right + 1.0, 1e-9 * left * right) << i;
      // b_i carries half the pairs from a_i and before to a_{i+1} and after.
      EXPECT_NEAR(r.raw[3 * i + 1], 0.5 * (left + 1) * (right - 2), 1e-9 * left * right) << i;
    }
    for (double x : r.raw) ASSERT_TRUE(std::isfinite(x));
  }
}

/// Dependencies of one source in long double (enough for the counts of a 300 x 300 grid), by a
/// plain Brandes with predecessor lists.
std::vector<long double> referenceDependencies(const Roadmap& rm, VertexId s) {
  const std::size_t n = rm.numVertices();
  std::vector<long long> dist(n, -1);
  std::vector<long double> sigma(n, 0), delta(n, 0);
  std::vector<VertexId> order;
  std::vector<std::vector<VertexId>> preds(n);
  std::vector<bool> settled(n, false);
  // Dijkstra over distance buckets (durations are small).
  std::vector<std::vector<VertexId>> buckets(1, {s});
  dist[s] = 0;
  sigma[s] = 1;
  for (std::size_t d = 0; d < buckets.size(); ++d) {
    for (std::size_t i = 0; i < buckets[d].size(); ++i) {
      const VertexId v = buckets[d][i];
      if (dist[v] != (long long)d || settled[v]) continue;
      settled[v] = true;
      order.push_back(v);
      for (EdgeId e = rm.edgesBegin(v); e < rm.edgesEnd(v); ++e) {
        const VertexId u = rm.target(e);
        const long long via = (long long)d + rm.duration(e);
        if (dist[u] < 0 || via < dist[u]) {
          dist[u] = via;
          sigma[u] = 0;
          preds[u].clear();
          if (buckets.size() <= std::size_t(via)) buckets.resize(std::size_t(via) + 1);
          buckets[std::size_t(via)].push_back(u);
        }
        if (via == dist[u]) {
          sigma[u] += sigma[v];
          preds[u].push_back(v);
        }
      }
    }
  }
  for (std::size_t i = order.size(); i-- > 0;) {
    const VertexId w = order[i];
    for (VertexId v : preds[w]) delta[v] += sigma[v] / sigma[w] * (1 + delta[w]);
  }
  delta[s] = 0;
  return delta;
}

TEST(Betweenness, CountsBeyondDoubleRangeOnLargeGrid) {
  // Corner to corner a 300 x 300 grid has about 1e178 shortest paths: the counts change block
  // along a diagonal band, where a vertex's predecessors (and successors) are in different
  // blocks.
  const int side = 300;
  const Roadmap unit = grid(side, side);
  std::vector<Edge> edges = edgesOf(unit);
  for (Edge& e : edges) e.duration = 2;
  const Roadmap weighted = makeRoadmap(unit.numVertices(), edges);
  const std::vector<VertexId> sources = {0, VertexId(side * side / 2 + side / 3),
                                         VertexId(side * side - 1)};
  for (const Roadmap* rm : {&unit, &weighted}) {
    const std::vector<double> sums = dependencySums(*rm, sources, 2);
    std::vector<long double> expected(rm->numVertices(), 0);
    for (VertexId s : sources) {
      const std::vector<long double> d = referenceDependencies(*rm, s);
      for (std::size_t v = 0; v < d.size(); ++v) expected[v] += d[v];
    }
    for (std::size_t v = 0; v < sums.size(); ++v) {
      ASSERT_NEAR(sums[v], double(expected[v]), 1e-9 * std::max(1.0, double(expected[v])))
          << (rm == &unit ? "unit" : "weighted") << " vertex " << v;
    }
  }
  EXPECT_THROW(dependencySums(unit, {VertexId(side * side)}, 1), std::invalid_argument);
}

TEST(Betweenness, ThreadCountChangesOnlySummationOrder) {
  MapGenParams p;
  p.kind = MapKind::Random;
  p.width = p.height = 20;
  const Roadmap rm = mapRoadmap(generateMap(p), 1);
  const BetweennessResult one = betweenness(rm, {1, 0, 1});
  const BetweennessResult four = betweenness(rm, {4, 0, 1});
  EXPECT_EQ(four.threads, 4u);
  expectNearAll(four.raw, one.raw, "4 threads vs 1");
  EXPECT_EQ(betweenness(rm, {4, 0, 1}).raw, four.raw);  // same thread count: bit for bit
}

TEST(Betweenness, SampledIsDeterministicPerSeedAndExactWithAllSources) {
  MapGenParams p;
  p.kind = MapKind::Room;
  p.width = p.height = 24;
  p.room_size = 5;
  const Roadmap rm = mapRoadmap(generateMap(p), 1);
  const std::size_t n = rm.numVertices();
  const BetweennessResult a = betweenness(rm, {2, 50, 11});
  EXPECT_FALSE(a.exact);
  EXPECT_EQ(a.sources, 50u);
  EXPECT_EQ(betweenness(rm, {2, 50, 11}).raw, a.raw);
  EXPECT_NE(betweenness(rm, {2, 50, 12}).raw, a.raw);
  const BetweennessResult exact = betweenness(rm, {2, 0, 1});
  for (std::size_t k : {n, n + 5}) {
    const BetweennessResult all = betweenness(rm, {2, k, 3});
    EXPECT_TRUE(all.exact);
    EXPECT_EQ(all.raw, exact.raw);
  }
  const BetweennessResult most = betweenness(rm, {2, n - 1, 3});
  EXPECT_FALSE(most.exact);
  EXPECT_NE(most.raw, exact.raw);
  // Both estimates are unbiased: their totals are close to the exact total.
  BetweennessParams uniform{2, 50, 11};
  uniform.scaling = SampleScaling::Uniform;
  const BetweennessResult u = betweenness(rm, uniform);
  EXPECT_NE(u.raw, a.raw);
  double se = 0, sa = 0, su = 0;
  for (std::size_t v = 0; v < n; ++v) {
    se += exact.raw[v];
    sa += a.raw[v];
    su += u.raw[v];
  }
  EXPECT_NEAR(sa / se, 1.0, 0.15);
  EXPECT_NEAR(su / se, 1.0, 0.15);
}

TEST(Betweenness, LinearScalingOverAllSourcesIsExact) {
  // Over all sources, the linear credits d(s, v) / d(s, t) + d(t, v) / d(s, t) of each pair add
  // up to 1: raw betweenness, without halving.
  for (const Roadmap& rm : {grid(6, 5), withRandomDurations(barbell(4), 2), cycle(8)}) {
    std::vector<VertexId> all(rm.numVertices());
    for (VertexId v = 0; v < all.size(); ++v) all[v] = v;
    expectNearAll(dependencySums(rm, all, 2, true), bruteForce(rm), "linear sums");
  }
  // Linear credits differ from plain ones for a single source: on a path 0-1-2 from source 0,
  // vertex 1 gets d(0,1) / d(0,2) = 1/2 of the path to 2.
  EXPECT_EQ(dependencySums(path(3), {0}, 1, true), (std::vector<double>{0.0, 0.5, 0.0}));
  EXPECT_EQ(dependencySums(path(3), {0}, 1, false), (std::vector<double>{0.0, 1.0, 0.0}));
}

TEST(Betweenness, SampledRanksAgreeWithExactOnStudyMap) {
  MRMP_REQUIRE_MOVINGAI(dir);
  const GridMap map = loadMovingAiMap((dir / "maps" / "random-32-32-10.map").string());
  const Roadmap rm = mapRoadmap(map, 1);
  const BetweennessResult exact = betweenness(rm);
  for (SampleScaling scaling : {SampleScaling::Uniform, SampleScaling::Linear}) {
    for (std::uint64_t seed : {1, 2, 3}) {
      BetweennessParams p{2, 64, seed};
      p.scaling = scaling;
      const BetweennessResult est = betweenness(rm, p);
      EXPECT_EQ(betweenness(rm, p).raw, est.raw);
      EXPECT_GE(spearmanCorrelation(est.raw, exact.raw), 0.9) << "seed " << seed;
    }
  }
}

TEST(Spearman, RanksWithTies) {
  EXPECT_DOUBLE_EQ(spearmanCorrelation({1, 2, 3, 4}, {10, 20, 30, 40}), 1.0);
  EXPECT_DOUBLE_EQ(spearmanCorrelation({1, 2, 3, 4}, {4, 3, 2, 1}), -1.0);
  EXPECT_DOUBLE_EQ(spearmanCorrelation({1, 2, 3}, {5, 5, 5}), 0.0);
  // Ranks (0.5, 0.5, 2) and (0, 1, 2): Pearson of the ranks.
  EXPECT_NEAR(spearmanCorrelation({1, 1, 2}, {1, 2, 3}), 0.8660254037844386, 1e-12);
  EXPECT_THROW(spearmanCorrelation({1, 2}, {1}), std::invalid_argument);
}

}  // namespace
}  // namespace mrmp
