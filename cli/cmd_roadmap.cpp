// `mrmp roadmap`: build hybrid grid roadmaps and report their size.

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/grid_options.hpp"
#include "cli/number_checks.hpp"
#include "cli/process_info.hpp"
#include "mrmp/envs/movingai.hpp"
#include "mrmp/envs/robot_body.hpp"
#include "mrmp/envs/workspace.hpp"
#include "mrmp/error.hpp"
#include "mrmp/roadmaps/hybrid_grid_roadmap.hpp"
#include "mrmp/roadmaps/roadmap_io.hpp"

namespace mrmp::cli {
namespace {

struct RoadmapOptions {
  std::string map;
  std::string maps_dir;
  std::vector<int> resolutions;
  double footprint = 0.5;
  std::size_t max_vertices = BuildBudget::kDefaultMaxVertices;
  std::string checker = "exact";
  std::string expect;
  std::string save;
  std::string graphml;
  std::string out;   // roadmap file, GraphML for .graphml/.xml
  std::string load;  // a roadmap file (either format) instead of a map
  bool json = false;
};

struct Built {
  HybridGridRoadmap roadmap;
  double seconds = 0.0;
};

Built buildOne(const GridMap& map, const std::string& file, int r, const RoadmapOptions& o) {
  HybridGridParams params;
  params.resolution = r;
  params.footprint = o.footprint;
  params.budget = BuildBudget::forVertices(o.max_vertices);
  const auto t0 = std::chrono::steady_clock::now();
  Built b;
  try {
    if (o.checker == "exact") {
      b.roadmap = buildHybridGridRoadmap(map, params);
    } else {
      const Workspace ws = gridWorkspace(map);
      const RobotBody robot = RobotBody::square(o.footprint);
      b.roadmap = buildHybridGridRoadmap(map, params, [&](double x, double y) {
        return !ws.obstacles->collides(robot.obstacleBody(), Pose2{x, y, 0.0});
      });
    }
  } catch (const BudgetError& e) {
    throw InputError(file + ": " + budgetMessage(e));
  }
  b.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return b;
}

// paper-table2.csv style file: header with `map`, `resolution`, `states` columns.
std::map<std::pair<std::string, int>, long long> readExpected(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ParseError(path, 0, "cannot open file");
  std::string line;
  if (!std::getline(in, line)) throw ParseError(path, 1, "empty file");
  auto split = [](const std::string& s) {
    std::vector<std::string> out;
    std::stringstream ss(s);
    std::string f;
    while (std::getline(ss, f, ',')) {
      if (!f.empty() && f.back() == '\r') f.pop_back();
      out.push_back(f);
    }
    return out;
  };
  const auto header = split(line);
  auto col = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw ParseError(path, 1, "no column '" + name + "'");
    return std::size_t(it - header.begin());
  };
  const std::size_t cm = col("map"), cr = col("resolution"), cs = col("states");
  std::map<std::pair<std::string, int>, long long> out;
  int lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line == "\r") continue;
    const auto f = split(line);
    if (f.size() <= std::max({cm, cr, cs})) throw ParseError(path, lineno, "too few fields");
    try {
      out[{f[cm], std::stoi(f[cr])}] = std::stoll(f[cs]);
    } catch (const std::exception&) {
      throw ParseError(path, lineno, "non-numeric resolution or states");
    }
  }
  return out;
}

// GraphML for a .graphml or .xml file, mrmp's roadmap format otherwise.
void writeRoadmapFile(const Roadmap& roadmap, const std::string& file) {
  const std::string ext = std::filesystem::path(file).extension().string();
  if (ext == ".graphml" || ext == ".xml") {
    exportGraphMl(roadmap, file);
  } else {
    saveRoadmap(roadmap, file);
  }
}

// A roadmap file (mrmp's format or GraphML): its size, and a copy with --out.
int runLoaded(const RoadmapOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const Roadmap rm = loadRoadmapFile(o.load);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!o.out.empty()) writeRoadmapFile(rm, o.out);
  const char* space = rm.space() == ConfigSpace::SE2 ? "SE2" : "R2";
  if (o.json) {
    nlohmann::json j;
    j["file"] = o.load;
    j["space"] = space;
    j["vertices"] = rm.numVertices();
    j["edges"] = rm.numEdges() / 2;
    j["lattice"] = rm.lattice().has_value();
    j["max_duration"] = rm.maxDuration();
    j["load_time_s"] = seconds;
    std::cout << j.dump() << "\n";
  } else {
    std::cout << "file           " << o.load << "\n"
              << "space          " << space << (rm.lattice() ? " (lattice)" : "") << "\n"
              << "vertices       " << rm.numVertices() << "\n"
              << "edges          " << rm.numEdges() / 2 << " (undirected, longest "
              << rm.maxDuration() << " timesteps)\n"
              << "load time      " << std::fixed << std::setprecision(3) << seconds << " s\n";
  }
  return kExitOk;
}

int runSingle(const RoadmapOptions& o) {
  const GridMap map = loadMovingAiMap(o.map);
  const int r = o.resolutions.empty() ? 1 : o.resolutions.front();
  const Built b = buildOne(map, o.map, r, o);
  const Roadmap& rm = *b.roadmap.roadmap;
  const std::size_t peak = peakRssBytes();
  if (!o.save.empty()) saveRoadmap(rm, o.save);
  if (!o.graphml.empty()) exportGraphMl(rm, o.graphml);
  if (!o.out.empty()) writeRoadmapFile(rm, o.out);
  if (o.json) {
    nlohmann::json j;
    j["map"] = map.name();
    j["resolution"] = r;
    j["vertices"] = rm.numVertices();
    j["edges"] = rm.numEdges() / 2;
    j["lattice_points"] = b.roadmap.lattice_points;
    j["build_time_s"] = b.seconds;
    j["roadmap_bytes"] = rm.memoryBytes();
    j["peak_rss_bytes"] = peak;
    j["checker"] = o.checker;
    std::cout << j.dump() << "\n";
  } else {
    std::cout << "map            " << map.name() << " (" << map.width() << " x " << map.height()
              << ")\n"
              << "resolution     " << r << "\n"
              << "lattice points " << b.roadmap.lattice_points << "\n"
              << "vertices       " << rm.numVertices() << "\n"
              << "edges          " << rm.numEdges() / 2 << " (undirected)\n"
              << "build time     " << std::fixed << std::setprecision(3) << b.seconds << " s\n"
              << "roadmap memory " << std::setprecision(1) << rm.memoryBytes() / 1048576.0
              << " MiB\n"
              << "peak memory    " << peak / 1048576.0 << " MiB\n";
  }
  return kExitOk;
}

int runDirectory(const RoadmapOptions& o) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(o.maps_dir)) throw InputError(o.maps_dir + ": not a directory");
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(o.maps_dir)) {
    if (e.path().extension() == ".map") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw InputError(o.maps_dir + ": no .map files");
  std::map<std::pair<std::string, int>, long long> expected;
  if (!o.expect.empty()) expected = readExpected(o.expect);
  const std::vector<int> rs = o.resolutions.empty() ? std::vector<int>{1, 2, 4} : o.resolutions;
  int checked = 0, mismatched = 0;
  nlohmann::json rows = nlohmann::json::array();
  if (!o.json) {
    std::cout << std::left << std::setw(22) << "map" << std::right << std::setw(4) << "r"
              << std::setw(10) << "vertices" << std::setw(10) << "edges" << std::setw(9) << "time_s"
              << (expected.empty() ? "" : "  expected") << "\n";
  }
  for (const auto& f : files) {
    const GridMap map = loadMovingAiMap(f.string());
    for (int r : rs) {
      const Built b = buildOne(map, f.string(), r, o);
      const auto v = static_cast<long long>(b.roadmap.roadmap->numVertices());
      const auto it = expected.find({map.name(), r});
      std::string verdict;
      if (it != expected.end()) {
        ++checked;
        if (it->second == v) {
          verdict = "ok";
        } else {
          ++mismatched;
          verdict = "MISMATCH (expected " + std::to_string(it->second) + ")";
        }
      } else if (!expected.empty()) {
        verdict = "not in table";
      }
      if (o.json) {
        rows.push_back({{"map", map.name()},
                        {"resolution", r},
                        {"vertices", v},
                        {"edges", b.roadmap.roadmap->numEdges() / 2},
                        {"build_time_s", b.seconds},
                        {"check", verdict}});
      } else {
        std::cout << std::left << std::setw(22) << map.name() << std::right << std::setw(4) << r
                  << std::setw(10) << v << std::setw(10) << b.roadmap.roadmap->numEdges() / 2
                  << std::setw(9) << std::fixed << std::setprecision(3) << b.seconds << "  "
                  << verdict << "\n";
      }
    }
  }
  if (o.json) {
    std::cout << nlohmann::json{{"roadmaps", rows},
                                {"checked", checked},
                                {"mismatched", mismatched}}
                     .dump()
              << "\n";
  } else if (!expected.empty()) {
    std::cout << checked << " checked, " << mismatched << " mismatched\n";
  }
  return mismatched == 0 ? kExitOk : kExitNotOk;
}

}  // namespace

Command addRoadmapCommand(CLI::App& app) {
  auto o = std::make_shared<RoadmapOptions>();
  CLI::App* sub = app.add_subcommand(
      "roadmap", "Build the hybrid grid roadmap of a MovingAI map and report its size");
  auto* map_opt = sub->add_option("-m,--map", o->map, "MovingAI .map file");
  auto* dir_opt =
      sub->add_option("--maps-dir", o->maps_dir, "Build every .map file of a directory (a table)");
  map_opt->excludes(dir_opt);
  sub->add_option("-r,--resolution", o->resolutions,
                  "Lattice points per cell (repeatable with --maps-dir; default 1, or 1 2 4)")
      ->check(integerAtLeast(1));
  sub->add_option("--footprint", o->footprint, "Side of the square robot, in cells")
      ->check(numberIn(0.0, 1.0, true))
      ->capture_default_str();
  addMaxVerticesOption(*sub, o->max_vertices);
  sub->add_option("--checker", o->checker,
                  "Footprint clearance: exact (integer arithmetic) or fcl (the geometry module)")
      ->check(CLI::IsMember({"exact", "fcl"}))
      ->capture_default_str();
  sub->add_option("--expect", o->expect,
                  "With --maps-dir: CSV with map,resolution,states columns to compare against "
                  "(exit 1 on any mismatch)");
  sub->add_option("--save", o->save, "With --map: write the roadmap in mrmp's roadmap format");
  sub->add_option("--graphml", o->graphml, "With --map: export the roadmap as GraphML");
  sub->add_option("--out", o->out,
                  "With --map or --load: write the roadmap here, as GraphML for a .graphml or .xml "
                  "file and in mrmp's roadmap format otherwise");
  sub->add_option("--load", o->load,
                  "Read a roadmap file (mrmp's format or GraphML, told apart by content) instead "
                  "of building one; prints its size (--out converts it)")
      ->check(CLI::ExistingFile)
      ->excludes(map_opt)
      ->excludes(dir_opt);
  sub->add_flag("--json", o->json, "Print JSON");
  return {sub, [o]() {
            if (!o->load.empty()) {
              if (!o->save.empty() || !o->graphml.empty() || !o->expect.empty()) {
                throw InputError("roadmap: --load takes --out, not --save, --graphml or --expect");
              }
              return runLoaded(*o);
            }
            if (o->map.empty() && o->maps_dir.empty()) {
              throw InputError("roadmap: give --map FILE, --maps-dir DIR or --load FILE");
            }
            if (!o->map.empty() && o->resolutions.size() > 1) {
              throw InputError("roadmap: --map takes a single --resolution");
            }
            if ((!o->save.empty() || !o->graphml.empty() || !o->out.empty()) && o->map.empty()) {
              throw InputError("roadmap: --save, --graphml and --out need --map");
            }
            if (!o->expect.empty() && o->maps_dir.empty()) {
              throw InputError("roadmap: --expect needs --maps-dir");
            }
            return o->map.empty() ? runDirectory(*o) : runSingle(*o);
          }};
}

}  // namespace mrmp::cli
