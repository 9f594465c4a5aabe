#include "mrmp/analysis/topology.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace mrmp {
namespace {

// Connected components of the vertices with mask[v] set, and the hop diameter of each
// (double-sweep BFS: exact on trees, a lower bound otherwise).
struct Components {
  std::vector<std::size_t> sizes;
  std::vector<std::size_t> diameters;
};

Components components(const Roadmap& rm, const std::vector<char>& mask) {
  const std::size_t n = rm.numVertices();
  Components out;
  std::vector<char> seen(n, 0);
  std::vector<std::int32_t> dist(n, -1);
  std::vector<VertexId> members, queue;
  // Farthest member from `from` within the component; distances left in dist for members.
  auto sweep = [&](VertexId from, std::size_t* ecc) {
    for (VertexId v : members) dist[v] = -1;
    queue.assign(1, from);
    dist[from] = 0;
    VertexId far = from;
    for (std::size_t h = 0; h < queue.size(); ++h) {
      const VertexId v = queue[h];
      if (dist[v] > dist[far]) far = v;
      for (EdgeId e = rm.edgesBegin(v); e < rm.edgesEnd(v); ++e) {
        const VertexId u = rm.target(e);
        if (mask[u] && dist[u] < 0) {
          dist[u] = dist[v] + 1;
          queue.push_back(u);
        }
      }
    }
    *ecc = std::size_t(dist[far]);
    return far;
  };
  for (VertexId s = 0; s < n; ++s) {
    if (!mask[s] || seen[s]) continue;
    members.assign(1, s);
    seen[s] = 1;
    for (std::size_t h = 0; h < members.size(); ++h) {
      const VertexId v = members[h];
      for (EdgeId e = rm.edgesBegin(v); e < rm.edgesEnd(v); ++e) {
        const VertexId u = rm.target(e);
        if (mask[u] && !seen[u]) {
          seen[u] = 1;
          members.push_back(u);
        }
      }
    }
    std::size_t ecc = 0;
    const VertexId a = sweep(s, &ecc);
    sweep(a, &ecc);
    out.sizes.push_back(members.size());
    out.diameters.push_back(ecc);
  }
  return out;
}

std::string format(const char* fmt, double a, double b) {
  char buf[200];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}

}  // namespace

std::string topologyClassName(TopologyClass c) {
  switch (c) {
    case TopologyClass::Open:
      return "open";
    case TopologyClass::Random:
      return "random";
    case TopologyClass::Narrow:
      return "narrow";
    case TopologyClass::Mixed:
      return "mixed";
  }
  return "open";
}

RoadmapSpace gridSpace(const GridMap& map, int resolution) {
  RoadmapSpace s;
  s.area_per_vertex = 1.0 / (double(resolution) * double(resolution));
  const double cells = double(map.width()) * double(map.height());
  if (cells > 0) s.free_fraction = double(map.numPassable()) / cells;
  return s;
}

BetweennessParams betweennessFor(const Roadmap& roadmap, const TopologyParams& params) {
  BetweennessParams p;
  p.threads = params.threads;
  p.seed = params.seed;
  p.samples = roadmap.numVertices() <= params.exact_max_vertices ? 0 : params.samples;
  p.scaling = SampleScaling::Linear;
  return p;
}

TopologyStats topologyStats(const Roadmap& roadmap, const BetweennessResult& bc,
                            const TopologyParams& params, const RoadmapSpace& space) {
  const std::size_t n = roadmap.numVertices();
  if (bc.raw.size() != n || bc.normalised.size() != n) {
    throw std::invalid_argument("topologyStats: betweenness of another roadmap");
  }
  TopologyStats st;
  st.vertices = n;
  st.edges = roadmap.numEdges() / 2;
  st.exact = bc.exact;
  st.sources = bc.sources;
  st.area_per_vertex = space.area_per_vertex;
  st.free_fraction = space.free_fraction;
  if (n == 0) return st;

  auto moments = [n](const std::vector<double>& x, double* mean, double* var, double* max) {
    double sum = 0, m = 0;
    for (double v : x) {
      sum += v;
      m = std::max(m, v);
    }
    *mean = sum / double(n);
    double ss = 0;
    for (double v : x) ss += (v - *mean) * (v - *mean);
    *var = ss / double(n);
    *max = m;
  };
  moments(bc.raw, &st.bc_mean, &st.bc_variance, &st.bc_max);
  moments(bc.normalised, &st.bc_norm_mean, &st.bc_norm_variance, &st.bc_norm_max);
  const double sd = std::sqrt(st.bc_variance);
  st.bc_cv = st.bc_mean > 0 ? sd / st.bc_mean : 0.0;
  if (st.bc_mean > 0 && roadmap.numEdges() > 0) {
    double jumps = 0;
    for (EdgeId e = 0; e < roadmap.numEdges(); ++e) {
      jumps += std::abs(bc.raw[roadmap.source(e)] - bc.raw[roadmap.target(e)]);
    }
    st.roughness = jumps / double(roadmap.numEdges()) / st.bc_mean;
  }

  st.high_threshold = st.bc_mean + params.high_sd * sd;
  st.low_threshold = params.low_fraction * st.bc_mean;
  std::vector<char> high(n), low(n);
  for (std::size_t v = 0; v < n; ++v) {
    high[v] = bc.raw[v] > st.high_threshold;
    low[v] = bc.raw[v] < st.low_threshold;
    st.high_vertices += std::size_t(high[v]);
    st.low_vertices += std::size_t(low[v]);
  }
  st.high_share = double(st.high_vertices) / double(n);
  st.low_share = double(st.low_vertices) / double(n);

  const Components hc = components(roadmap, high);
  st.high_components = hc.sizes.size();
  std::size_t chain_vertices = 0;
  double elongation_sum = 0;
  for (std::size_t i = 0; i < hc.sizes.size(); ++i) {
    const double d = double(hc.diameters[i]) + 1.0;
    const double elongation = d * d / double(hc.sizes[i]);
    elongation_sum += elongation * double(hc.sizes[i]);
    st.high_largest = std::max(st.high_largest, hc.sizes[i]);
    if (elongation >= params.chain_min_elongation) {
      ++st.high_chains;
      chain_vertices += hc.sizes[i];
    } else {
      ++st.high_peaks;
    }
  }
  if (st.high_vertices > 0) {
    st.high_chain_share = double(chain_vertices) / double(st.high_vertices);
    st.high_mean_elongation = elongation_sum / double(st.high_vertices);
  }

  std::vector<std::size_t> regions = components(roadmap, low).sizes;
  regions.erase(std::remove_if(regions.begin(), regions.end(),
                               [&](std::size_t s) { return s < params.min_region_vertices; }),
                regions.end());
  std::sort(regions.begin(), regions.end());
  st.low_regions = regions.size();
  std::size_t large_vertices = 0;
  for (std::size_t s : regions) {
    if (double(s) * space.area_per_vertex >= params.large_open_space_cells) {
      ++st.large_low_regions;
      large_vertices += s;
    }
  }
  if (!regions.empty()) {
    st.largest_low_region_cells = double(regions.back()) * space.area_per_vertex;
    const std::size_t m = regions.size();
    const double median =
        m % 2 ? double(regions[m / 2]) : 0.5 * double(regions[m / 2 - 1] + regions[m / 2]);
    st.median_low_region_cells = median * space.area_per_vertex;
  }
  st.large_low_share = double(large_vertices) / double(n);
  return st;
}

TopologyClass classifyTopology(const TopologyStats& st, const TopologyParams& p,
                               std::vector<std::string>* evidence) {
  auto note = [evidence](const std::string& line) {
    if (evidence) evidence->push_back(line);
  };
  const bool few_high = st.high_share < p.open_max_high_share;
  const bool one_rim = st.low_regions <= p.open_max_low_regions;
  note(format("open? high-centrality share %.4f (< %.4f: ", st.high_share, p.open_max_high_share) +
       (few_high ? "yes" : "no") + "), " + std::to_string(st.low_regions) +
       " low-centrality regions (<= " + std::to_string(p.open_max_low_regions) + ": " +
       (one_rim ? "yes" : "no") + ")");
  if (few_high && one_rim) {
    note("-> open: BC is one smooth hill, without outlying vertices or separate low regions");
    return TopologyClass::Open;
  }
  const bool spread = st.bc_cv < p.random_max_cv;
  const bool rough = st.roughness >= p.random_min_roughness;
  note(format("random? BC coefficient of variation %.3f (< %.3f: ", st.bc_cv, p.random_max_cv) +
       (spread ? "yes" : "no") +
       format("), roughness %.3f (>= %.3f: ", st.roughness, p.random_min_roughness) +
       (rough ? "yes" : "no") + ")");
  if (spread && rough) {
    note("-> random: BC rough but with no distinct structure");
    return TopologyClass::Random;
  }
  note(std::to_string(st.high_chains) + " high-centrality chains (narrow passages), " +
       std::to_string(st.high_peaks) + " peaks (bottlenecks)");
  const bool large = st.largest_low_region_cells >= p.large_open_space_cells;
  note(format("large open spaces? largest low-centrality region %.0f cells (>= %.0f: ",
              st.largest_low_region_cells, p.large_open_space_cells) +
       (large ? "yes" : "no") + "), " + std::to_string(st.large_low_regions) + " such regions");
  if (large) {
    note("-> mixed: large open spaces and narrow passages");
    return TopologyClass::Mixed;
  }
  note("-> narrow: narrow passages and bottlenecks between small open spaces");
  return TopologyClass::Narrow;
}

TopologyReport analyseTopology(const Roadmap& roadmap, const BetweennessResult& bc,
                               const TopologyParams& params, const RoadmapSpace& space) {
  TopologyReport r;
  r.stats = topologyStats(roadmap, bc, params, space);
  r.topology_class = classifyTopology(r.stats, params, &r.evidence);
  return r;
}

TopologyReport analyseTopology(const Roadmap& roadmap, const TopologyParams& params,
                               const RoadmapSpace& space) {
  return analyseTopology(roadmap, betweenness(roadmap, betweennessFor(roadmap, params)), params,
                         space);
}

}  // namespace mrmp
