#include "mrmp/experiments/advice_data.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <tuple>

#include "mrmp/envs/movingai.hpp"
#include "mrmp/error.hpp"
#include "mrmp/experiments/csv_table.hpp"
#include "mrmp/experiments/svg_plot.hpp"
#include "mrmp/roadmaps/hybrid_grid_roadmap.hpp"

namespace mrmp {
namespace {

namespace fs = std::filesystem;

std::string percent(const PolicyScore& s, bool faster) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f %%", 100.0 * (faster ? s.fasterRate() : s.solvedRate()));
  return buf;
}

/// The solver a report label stands for: cbs, cbswp, or one of them with "[params]".
std::optional<SolverChoice> choiceOfLabel(const std::string& label) {
  const std::string base = label.substr(0, label.find('['));
  return parseSolverChoice(base);
}

}  // namespace

MapAdviceFacts mapAdviceFacts(const GridMap& map, int resolution, const MapAdviceOptions& options) {
  const int r = options.topology_resolution > 0 ? options.topology_resolution : resolution;
  if (r < 1) throw InputError("advice: resolution must be at least 1");
  HybridGridParams hp;
  hp.resolution = r;
  hp.footprint = options.footprint;
  const HybridGridRoadmap grid = buildHybridGridRoadmap(map, hp);
  MapAdviceFacts f;
  f.map_name = map.name();
  f.topology = analyseTopology(*grid.roadmap, options.topology, gridSpace(map, r));
  f.topology_resolution = r;
  f.free_cells = double(map.numPassable());
  return f;
}

AdviceInput gridAdviceInput(const MapAdviceFacts& facts, int agents, int resolution) {
  AdviceInput in;
  in.topology = facts.topology.stats;
  in.topology_class = facts.topology.topology_class;
  in.agents = agents;
  in.resolution = double(resolution);
  in.free_area = facts.free_cells;
  return in;
}

RoadmapAdviceFacts roadmapAdviceFacts(const Roadmap& roadmap, std::optional<double> free_area,
                                      const std::string& basis, const TopologyParams& params) {
  RoadmapAdviceFacts f;
  const std::size_t n = roadmap.numVertices();
  if (free_area) {
    f.free_area = *free_area;
    f.free_area_basis = basis;
  } else if (const auto& lattice = roadmap.lattice()) {
    f.free_area = double(n) * lattice->spacing * lattice->spacing;
    f.free_area_basis = "lattice points x spacing^2";
  } else if (n > 0 && roadmap.dimension() >= 2) {
    double lo[2] = {roadmap.config(0)[0], roadmap.config(0)[1]};
    double hi[2] = {lo[0], lo[1]};
    for (VertexId v = 0; v < n; ++v) {
      for (int d = 0; d < 2; ++d) {
        lo[d] = std::min(lo[d], roadmap.config(v)[d]);
        hi[d] = std::max(hi[d], roadmap.config(v)[d]);
      }
    }
    f.free_area = (hi[0] - lo[0]) * (hi[1] - lo[1]);
    f.free_area_basis = "bounding box of the roadmap's vertices";
  }
  RoadmapSpace space;
  if (n > 0 && f.free_area > 0) {
    space.area_per_vertex = f.free_area / double(n);
    f.resolution = std::sqrt(double(n) / f.free_area);
  }
  f.topology = analyseTopology(roadmap, params, space);
  return f;
}

AdviceInput roadmapAdviceInput(const RoadmapAdviceFacts& facts, int agents) {
  AdviceInput in;
  in.topology = facts.topology.stats;
  in.topology_class = facts.topology.topology_class;
  in.agents = agents;
  in.resolution = facts.resolution;
  in.free_area = facts.free_area;
  return in;
}

const MapAdviceFacts& MapAdviceCache::facts(const std::string& map_file, const GridMap& map,
                                            int resolution) {
  auto& slot = facts_[{map_file, measuredAt(resolution)}];
  if (!slot) slot = std::make_unique<MapAdviceFacts>(mapAdviceFacts(map, resolution, options_));
  return *slot;
}

const MapAdviceFacts& MapAdviceCache::facts(const std::string& map_file, int resolution) {
  const auto it = facts_.find({map_file, measuredAt(resolution)});
  if (it != facts_.end()) return *it->second;
  return facts(map_file, loadMovingAiMap(map_file), resolution);
}

MapFileLookup mapFileLookup(const std::string& maps_dir, const std::string& results_file) {
  if (!maps_dir.empty()) {
    if (!fs::is_directory(maps_dir)) throw InputError("--maps: no such folder: " + maps_dir);
    return [maps_dir](const std::string& name) -> std::optional<std::string> {
      const fs::path file = fs::path(maps_dir) / (name + ".map");
      if (fs::is_regular_file(file)) return file.string();
      return std::nullopt;
    };
  }
  auto listed = std::make_shared<std::map<std::string, std::string>>();
  const fs::path list = fs::path(results_file).parent_path() / "maps.csv";
  if (!results_file.empty() && fs::is_regular_file(list)) {
    const CsvTable t = readCsv(list.string());
    const std::size_t name = t.requireColumn("map_name");
    const std::size_t file = t.requireColumn("map_file");
    for (const auto& row : t.rows) (*listed)[row[name]] = row[file];
  }
  return [listed](const std::string& name) -> std::optional<std::string> {
    const auto it = listed->find(name);
    if (it != listed->end() && fs::is_regular_file(it->second)) return it->second;
    return std::nullopt;
  };
}

AdviceCaseSet adviceCases(const ReportData& data, const MapFileLookup& lookup,
                          MapAdviceCache& cache, std::optional<double> time_limit_s) {
  using Key = std::tuple<std::string, int, std::string, int>;
  std::map<Key, std::array<std::optional<double>, 2>> outcomes;
  for (const ReportRecord& r : data.records) {
    const auto choice = choiceOfLabel(r.solver);
    if (!choice) continue;
    auto& slot = outcomes[Key{r.map, r.resolution, r.unit, r.agents}];
    const bool solved = r.solved && (!time_limit_s || r.time_s <= *time_limit_s);
    if (!solved) continue;
    auto& t = slot[std::size_t(*choice)];
    if (!t || r.time_s < *t) t = r.time_s;
  }
  AdviceCaseSet out;
  std::map<std::string, std::optional<std::string>> files;
  for (const auto& [key, times] : outcomes) {
    const auto& [map, r, unit, agents] = key;
    if (!times[0] && !times[1]) {
      ++out.unsolved;
      continue;
    }
    auto file = files.find(map);
    if (file == files.end()) {
      file = files.emplace(map, lookup ? lookup(map) : std::nullopt).first;
      if (!file->second) out.missing_maps.push_back(map);
    }
    if (!file->second) continue;
    AdviceCase c;
    c.map = map;
    c.resolution = r;
    c.scenario = unit;
    c.agents = agents;
    c.input = gridAdviceInput(cache.facts(*file->second, r), agents, r);
    c.solved_s = times;
    out.cases.push_back(std::move(c));
  }
  return out;
}

std::optional<AdviceSection> adviceReportSection(const ReportData& data,
                                                 const MapFileLookup& lookup) {
  bool has[2] = {false, false};
  for (const std::string& label : data.solvers) {
    if (const auto c = choiceOfLabel(label)) has[std::size_t(*c)] = true;
  }
  if (!has[0] || !has[1]) return std::nullopt;
  MapAdviceCache cache;
  const AdviceCaseSet set = adviceCases(data, lookup, cache);
  if (set.cases.empty()) return std::nullopt;
  AdviceSection s;
  const AdviceParams params;
  s.evaluation = evaluateAdvice(set.cases, params);
  AdviceParams fast = params;
  fast.prefer = Preference::Fast;
  PolicyScore flowchart_fast;
  for (const AdviceCase& c : set.cases)
    flowchart_fast.add(c, adviseByFlowchart(c.input, fast).choice);

  const AdviceEvaluation& ev = s.evaluation;
  const std::vector<std::pair<std::string, const PolicyScore*>> rows = {
      {"flowchart (prefer complete)", &ev.all.flowchart},
      {"flowchart (prefer fast)", &flowchart_fast},
      {"learned tree (leave-one-map-out)", &ev.all.learned},
      {"always CBS", &ev.all.always_cbs},
      {"always CBSw/P", &ev.all.always_cbswp}};
  const std::string intro =
      std::to_string(ev.cases) +
      " cases (map, resolution, scenario, agents) that CBS or CBSw/P "
      "solved, on " +
      std::to_string(ev.per_map.size()) +
      " maps. <em>solved</em>: the pick "
      "solved the case; <em>faster</em>: the pick was the faster solver (or the only one that "
      "solved it). The learned tree predicts each map after being fitted on the other maps only.";
  s.html = "<h2>Solver advice</h2>\n<p>" + intro +
           "</p>\n<table>\n<tr><th>policy</th>"
           "<th>solved</th><th>faster</th></tr>\n";
  s.markdown =
      "\n## Solver advice\n\n" + intro + "\n\n| policy | solved | faster |\n|---|---:|---:|\n";
  for (const auto& [name, score] : rows) {
    s.html += "<tr><td>" + name + "</td><td>" + percent(*score, false) + "</td><td>" +
              percent(*score, true) + "</td></tr>\n";
    s.markdown +=
        "| " + name + " | " + percent(*score, false) + " | " + percent(*score, true) + " |\n";
  }
  s.html +=
      "</table>\n<table>\n<tr><th>map</th><th>class</th><th>cases</th><th>flowchart</th>"
      "<th>learned</th><th>always CBS</th><th>always CBSw/P</th></tr>\n";
  s.markdown +=
      "\nPer map (solved / faster):\n\n| map | class | cases | flowchart | learned | "
      "always CBS | always CBSw/P |\n|---|---|---:|---:|---:|---:|---:|\n";
  std::map<std::string, std::string> classes;
  for (const AdviceCase& c : set.cases) classes[c.map] = topologyClassName(c.input.topology_class);
  for (const auto& [map, sc] : ev.per_map) {
    std::string cells;
    std::string md;
    for (const PolicyScore* p : {&sc.flowchart, &sc.learned, &sc.always_cbs, &sc.always_cbswp}) {
      const std::string both = percent(*p, false) + " / " + percent(*p, true);
      cells += "<td>" + both + "</td>";
      md += " " + both + " |";
    }
    s.html += "<tr><td>" + xmlEscape(map) + "</td><td>" + classes[map] + "</td><td>" +
              std::to_string(sc.flowchart.cases) + "</td>" + cells + "</tr>\n";
    s.markdown += "| " + map + " | " + classes[map] + " | " + std::to_string(sc.flowchart.cases) +
                  " |" + md + "\n";
  }
  s.html += "</table>\n";
  if (!set.missing_maps.empty()) {
    std::string names;
    for (const std::string& m : set.missing_maps) names += (names.empty() ? "" : ", ") + m;
    s.html += "<p>Maps not found, left out: " + xmlEscape(names) + "</p>\n";
    s.markdown += "\nMaps not found, left out: " + names + "\n";
  }
  return s;
}

}  // namespace mrmp
