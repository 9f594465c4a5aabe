// `mrmp topology`: betweenness centrality of a roadmap, the statistics of the study's topology
// flowchart and the class they lead to; BC values as CSV and a heatmap as SVG.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/number_checks.hpp"
#include "mrmp/analysis/betweenness.hpp"
#include "mrmp/analysis/topology.hpp"
#include "mrmp/envs/movingai.hpp"
#include "mrmp/envs/problem.hpp"
#include "mrmp/envs/problem_file.hpp"
#include "mrmp/error.hpp"
#include "mrmp/roadmaps/hybrid_grid_roadmap.hpp"
#include "mrmp/svg_text.hpp"

namespace mrmp::cli {
namespace {

struct TopologyOptions {
  std::string map;
  std::string problem;
  int resolution = 1;
  double footprint = 0.5;
  int samples = 0;  // 0: exact up to TopologyParams::exact_max_vertices, then 512
  int threads = 0;  // 0: the number of cores
  std::uint64_t seed = 1;
  bool json = false;
  std::string values;
  std::string image;
};

// The roadmap analysed, with what is known of its space.
struct Subject {
  std::string name;
  std::string kind;  // grid, prm, prmstar, lattice
  int resolution = 0;
  std::shared_ptr<const Roadmap> roadmap;
  std::shared_ptr<const GridMap> map;  // for obstacles in the image; may be null
  RoadmapSpace space;
  double min_x = 0, min_y = 0, max_x = 0, max_y = 0;  // workspace bounds
};

Subject fromMap(const TopologyOptions& o) {
  Subject s;
  auto map = std::make_shared<GridMap>(loadMovingAiMap(o.map));
  HybridGridParams p;
  p.resolution = o.resolution;
  p.footprint = o.footprint;
  try {
    s.roadmap = buildHybridGridRoadmap(*map, p).roadmap;
  } catch (const InputError& e) {
    const std::string what = e.what();
    if (what.rfind(o.map, 0) == 0) throw;
    throw InputError(o.map + ": " + what);
  }
  s.name = map->name();
  s.kind = "grid";
  s.resolution = o.resolution;
  s.space = gridSpace(*map, o.resolution);
  s.max_x = map->width();
  s.max_y = map->height();
  s.map = std::move(map);
  return s;
}

const char* kindName(RoadmapKind k) {
  switch (k) {
    case RoadmapKind::Grid:
      return "grid";
    case RoadmapKind::Prm:
      return "prm";
    case RoadmapKind::PrmStar:
      return "prmstar";
    case RoadmapKind::Lattice:
      return "lattice";
  }
  return "prm";
}

// The roadmap of the problem's first robot type. Its area per vertex: 1 / r^2 on a grid,
// spacing^2 on a lattice, else the free area (passable cells of a map, or the bounds) over the
// vertex count.
Subject fromProblem(const TopologyOptions& o) {
  const ProblemSpec spec = parseProblemFile(o.problem);
  const std::shared_ptr<const ProblemSetting> setting = buildSetting(spec);
  if (setting->types.empty()) throw InputError(o.problem + ": no robots");
  Subject s;
  s.name = spec.name;
  s.kind = kindName(setting->representation.kind);
  s.roadmap = setting->types.front().roadmap;
  s.map = setting->map;
  s.min_x = setting->workspace.min_x;
  s.min_y = setting->workspace.min_y;
  s.max_x = setting->workspace.max_x;
  s.max_y = setting->workspace.max_y;
  const double n = std::max<double>(1.0, double(s.roadmap->numVertices()));
  if (setting->grid) {
    s.resolution = setting->grid->resolution;
    s.space = gridSpace(*s.map, s.resolution);
  } else if (s.roadmap->lattice()) {
    const double d = s.roadmap->lattice()->spacing;
    s.space.area_per_vertex = d * d;
  } else if (s.map) {
    s.space.area_per_vertex = double(s.map->numPassable()) / n;
  } else {
    s.space.area_per_vertex = (s.max_x - s.min_x) * (s.max_y - s.min_y) / n;
  }
  if (s.map && !setting->grid) {
    s.space.free_fraction =
        double(s.map->numPassable()) / (double(s.map->width()) * double(s.map->height()));
  }
  return s;
}

// Jet-like colour scale, blue (0) - cyan - green - yellow - red (1).
std::string colour(double t) {
  t = std::clamp(t, 0.0, 1.0);
  auto channel = [t](double centre) {
    return std::clamp(1.5 - std::abs(4.0 * t - centre), 0.0, 1.0);
  };
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", int(std::lround(255 * channel(3.0))),
                int(std::lround(255 * channel(2.0))), int(std::lround(255 * channel(1.0))));
  return buf;
}

std::string num(double x) {
  std::ostringstream s;
  s << std::setprecision(6) << x;
  return s.str();
}

// Edges drawn under the dots of a non-lattice roadmap, up to this many.
constexpr std::size_t kMaxDrawnEdges = 20000;

// Heatmap: blocked cells of a map black, one square (lattice roadmaps) or dot (others, over
// their edges) per vertex, coloured by sqrt(BC / max BC) in 32 levels. Squares of a level are
// merged into horizontal runs and written as one path per level, so the file stays small at any
// resolution.
void writeHeatmap(const std::string& file, const Subject& s, const std::vector<double>& bc) {
  std::ofstream out(file);
  if (!out) throw InputError(file + ": cannot write");
  const Roadmap& rm = *s.roadmap;
  const double width = s.max_x - s.min_x, height = s.max_y - s.min_y;
  const double scale = 800.0 / std::max({width, height, 1e-9});
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" shape-rendering=\"crispEdges\" width=\""
      << num(width * scale) << "\" height=\"" << num(height * scale) << "\" viewBox=\""
      << num(s.min_x) << ' ' << num(s.min_y) << ' ' << num(width) << ' ' << num(height) << "\">\n"
      << "<title>" << xmlEscape(s.name) << ": betweenness centrality (blue low, red high)</title>\n"
      << "<rect x=\"" << num(s.min_x) << "\" y=\"" << num(s.min_y) << "\" width=\"" << num(width)
      << "\" height=\"" << num(height) << "\" fill=\"#ffffff\"/>\n";
  if (s.map) {
    std::ostringstream d;
    for (int y = 0; y < s.map->height(); ++y) {
      for (int x = 0; x < s.map->width();) {
        if (!s.map->blocked(x, y)) {
          ++x;
          continue;
        }
        int end = x;
        while (end < s.map->width() && s.map->blocked(end, y)) ++end;
        d << 'M' << x << ' ' << y << 'h' << end - x << "v1h" << x - end << 'z';
        x = end;
      }
    }
    out << "<path fill=\"#000000\" d=\"" << d.str() << "\"/>\n";
  }
  const double top = bc.empty() ? 0.0 : *std::max_element(bc.begin(), bc.end());
  constexpr int kLevels = 32;
  auto level = [&](VertexId v) {
    return top > 0 ? std::min(kLevels - 1, int(std::sqrt(bc[v] / top) * kLevels)) : 0;
  };
  std::vector<std::ostringstream> paths(kLevels);
  if (const auto& lat = rm.lattice()) {
    // Lattice units: vertex (i, j) covers [i - 1/2, i + 1/2] x [j - 1/2, j + 1/2].
    for (VertexId v = 0; v < rm.numVertices();) {
      const int lv = level(v);
      VertexId end = v + 1;
      while (end < rm.numVertices() && rm.latticeY(end) == rm.latticeY(v) &&
             rm.latticeX(end) == rm.latticeX(end - 1) + 1 && level(end) == lv) {
        ++end;
      }
      paths[lv] << 'M' << 2 * rm.latticeX(v) - 1 << ' ' << 2 * rm.latticeY(v) - 1 << 'h'
                << 2 * (end - v) << "v2h" << -2 * int(end - v) << 'z';
      v = end;
    }
    out << "<g transform=\"translate(" << num(lat->origin_x) << ' ' << num(lat->origin_y)
        << ") scale(" << num(lat->spacing / 2) << ")\">\n";
    for (int l = 0; l < kLevels; ++l) {
      if (paths[l].tellp() > 0) {
        out << "<path fill=\"" << colour((l + 0.5) / kLevels) << "\" d=\"" << paths[l].str()
            << "\"/>\n";
      }
    }
    out << "</g>\n";
  } else {
    const double r = 0.25 * std::sqrt(std::max(s.space.area_per_vertex, 1e-12));
    if (rm.numEdges() <= 2 * kMaxDrawnEdges) {
      std::ostringstream d;
      for (EdgeId e = 0; e < rm.numEdges(); ++e) {
        if (rm.source(e) > rm.target(e)) continue;
        const double *a = rm.config(rm.source(e)), *b = rm.config(rm.target(e));
        d << 'M' << num(a[0]) << ' ' << num(a[1]) << 'L' << num(b[0]) << ' ' << num(b[1]);
      }
      out << "<path stroke=\"#a0a0a0\" stroke-width=\"" << num(r / 4) << "\" fill=\"none\" d=\""
          << d.str() << "\"/>\n";
    }
    for (VertexId v = 0; v < rm.numVertices(); ++v) {
      const double* c = rm.config(v);
      out << "<circle cx=\"" << num(c[0]) << "\" cy=\"" << num(c[1]) << "\" r=\"" << num(r)
          << "\" fill=\"" << colour((level(v) + 0.5) / kLevels) << "\"/>\n";
    }
  }
  out << "</svg>\n";
  if (!out) throw InputError(file + ": cannot write");
}

void writeValues(const std::string& file, const Roadmap& rm, const std::vector<double>& bc) {
  std::ofstream out(file);
  if (!out) throw InputError(file + ": cannot write");
  out << "x,y,bc\n" << std::setprecision(12);
  for (VertexId v = 0; v < rm.numVertices(); ++v) {
    const double* c = rm.config(v);
    out << c[0] << ',' << c[1] << ',' << bc[v] << '\n';
  }
  if (!out) throw InputError(file + ": cannot write");
}

nlohmann::json statsJson(const Subject& s, const TopologyReport& rep, const BetweennessResult& bc) {
  const TopologyStats& t = rep.stats;
  nlohmann::json j;
  j["class"] = topologyClassName(rep.topology_class);
  j["name"] = s.name;
  j["roadmap"] = s.kind;
  if (s.resolution > 0) j["resolution"] = s.resolution;
  j["vertices"] = t.vertices;
  j["edges"] = t.edges;
  j["exact"] = t.exact;
  j["sources"] = t.sources;
  j["weighted"] = bc.weighted;
  j["bc_seconds"] = bc.seconds;
  j["area_per_vertex"] = t.area_per_vertex;
  j["free_fraction"] = t.free_fraction ? nlohmann::json(*t.free_fraction) : nlohmann::json();
  j["bc_mean"] = t.bc_mean;
  j["bc_variance"] = t.bc_variance;
  j["bc_max"] = t.bc_max;
  j["bc_norm_mean"] = t.bc_norm_mean;
  j["bc_norm_variance"] = t.bc_norm_variance;
  j["bc_norm_max"] = t.bc_norm_max;
  j["bc_cv"] = t.bc_cv;
  j["roughness"] = t.roughness;
  j["high_threshold"] = t.high_threshold;
  j["high_vertices"] = t.high_vertices;
  j["high_share"] = t.high_share;
  j["high_components"] = t.high_components;
  j["high_chains"] = t.high_chains;
  j["high_peaks"] = t.high_peaks;
  j["high_chain_share"] = t.high_chain_share;
  j["high_mean_elongation"] = t.high_mean_elongation;
  j["high_largest"] = t.high_largest;
  j["low_threshold"] = t.low_threshold;
  j["low_vertices"] = t.low_vertices;
  j["low_share"] = t.low_share;
  j["low_regions"] = t.low_regions;
  j["large_low_regions"] = t.large_low_regions;
  j["largest_low_region_cells"] = t.largest_low_region_cells;
  j["median_low_region_cells"] = t.median_low_region_cells;
  j["large_low_share"] = t.large_low_share;
  j["evidence"] = rep.evidence;
  return j;
}

std::string plural(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

void printText(const Subject& s, const TopologyReport& rep, const BetweennessResult& bc,
               const TopologyParams& p) {
  const TopologyStats& t = rep.stats;
  std::ostream& o = std::cout;
  o << std::setprecision(4);
  o << "roadmap        " << s.name << " (" << s.kind;
  if (s.resolution > 0) o << ", r = " << s.resolution;
  o << "): " << t.vertices << " vertices, " << t.edges << " edges\n";
  o << "betweenness    " << (t.exact ? "exact" : "sampled") << ", " << t.sources << " sources, "
    << (bc.weighted ? "weighted (edge durations)" : "unweighted") << ", " << std::fixed
    << std::setprecision(2) << bc.seconds << " s\n"
    << std::defaultfloat << std::setprecision(4);
  if (t.free_fraction) o << "free space     " << *t.free_fraction << " of the map's cells\n";
  o << "BC raw         mean " << t.bc_mean << ", variance " << t.bc_variance << ", max " << t.bc_max
    << "\n"
    << "BC normalised  mean " << t.bc_norm_mean << ", variance " << t.bc_norm_variance << ", max "
    << t.bc_norm_max << "\n"
    << "BC spread      coefficient of variation " << t.bc_cv << ", roughness " << t.roughness
    << "\n"
    << "high BC        " << plural(t.high_vertices, "vertex", "vertices") << " (" << t.high_share
    << " of all; BC > mean + " << p.high_sd << " sd) in "
    << plural(t.high_components, "component", "components") << ": "
    << plural(t.high_chains, "chain", "chains") << " (narrow passages), "
    << plural(t.high_peaks, "peak", "peaks") << " (bottlenecks); " << t.high_chain_share
    << " of the vertices in chains\n"
    << "low BC         " << plural(t.low_vertices, "vertex", "vertices") << " (" << t.low_share
    << " of all; BC < " << p.low_fraction << " mean) in "
    << plural(t.low_regions, "region", "regions") << ": largest " << t.largest_low_region_cells
    << " cells, median " << t.median_low_region_cells << "; "
    << plural(t.large_low_regions, "large open space", "large open spaces")
    << " (>= " << p.large_open_space_cells << " cells, " << t.large_low_share
    << " of all vertices)\n";
  o << "class          " << topologyClassName(rep.topology_class) << "\n";
  for (const std::string& line : rep.evidence) o << "  " << line << "\n";
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

int run(const TopologyOptions& o, bool resolution_given, bool footprint_given) {
  if (o.map.empty() == o.problem.empty()) {
    throw InputError("topology: give --map FILE or --problem FILE (one of them)");
  }
  if (!o.problem.empty() && (resolution_given || footprint_given)) {
    throw InputError(std::string("topology: ") +
                     (resolution_given ? "--resolution" : "--footprint") +
                     " is for --map; a problem file names its roadmap");
  }
  if (!o.image.empty() && !endsWith(o.image, ".svg")) {
    throw InputError("topology: --image writes SVG: give a FILE.svg (got " + o.image + ")");
  }
  const Subject s = o.map.empty() ? fromProblem(o) : fromMap(o);
  TopologyParams params;
  params.seed = o.seed;
  if (o.threads > 0) params.threads = unsigned(o.threads);
  BetweennessParams bp = betweennessFor(*s.roadmap, params);
  if (o.samples > 0) {
    bp.samples = std::size_t(o.samples);
    params.samples = bp.samples;
  }
  const BetweennessResult bc = betweenness(*s.roadmap, bp);
  const TopologyReport rep = analyseTopology(*s.roadmap, bc, params, s.space);
  if (!o.values.empty()) writeValues(o.values, *s.roadmap, bc.raw);
  if (!o.image.empty()) writeHeatmap(o.image, s, bc.raw);
  if (o.json) {
    std::cout << statsJson(s, rep, bc).dump() << "\n";
  } else {
    printText(s, rep, bc, params);
  }
  return kExitOk;
}

}  // namespace

Command addTopologyCommand(CLI::App& app) {
  auto o = std::make_shared<TopologyOptions>();
  CLI::App* sub = app.add_subcommand(
      "topology",
      "Betweenness centrality of a roadmap: the study's topology statistics and class "
      "(open, random, narrow, mixed)");
  sub->add_option("-m,--map", o->map, "MovingAI .map file (its hybrid grid roadmap)")
      ->check(CLI::ExistingFile);
  sub->add_option("--problem", o->problem,
                  "Problem file (YAML): the roadmap of its first robot type")
      ->check(CLI::ExistingFile);
  auto* r = sub->add_option("-r,--resolution", o->resolution, "Lattice points per cell (--map)")
                ->check(integerAtLeast(1))
                ->capture_default_str();
  auto* fp =
      sub->add_option("--footprint", o->footprint, "Side of the square robot, in cells (--map)")
          ->check(numberIn(0, 1e6, true))
          ->capture_default_str();
  sub->add_option("--samples", o->samples,
                  "BC from K random source pivots (default: exact up to 5000 vertices, else 512)")
      ->check(integerAtLeast(1));
  sub->add_option("--threads", o->threads, "BC threads (default: the number of cores)")
      ->check(integerIn(1, 1024));
  sub->add_option("--seed", o->seed, "Seed of the pivots")
      ->check(nonNegativeInteger())
      ->capture_default_str();
  sub->add_flag("--json", o->json, "Print one JSON object");
  sub->add_option("--values", o->values, "Write x,y,bc (raw BC) per roadmap vertex to a CSV file");
  sub->add_option("--image", o->image,
                  "Write a heatmap to an SVG file (blue low to red high BC, obstacles black)");
  return {sub, [o, r, fp]() { return run(*o, r->count() > 0, fp->count() > 0); }};
}

}  // namespace mrmp::cli
