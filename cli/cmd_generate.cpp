// `mrmp generate map|scen|problem`: writes generated MovingAI .map and .scen files, and robot
// problem files.

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/number_checks.hpp"
#include "mrmp/envs/map_generator.hpp"
#include "mrmp/envs/movingai.hpp"
#include "mrmp/envs/problem_generator.hpp"
#include "mrmp/error.hpp"
#include "mrmp/number_text.hpp"

namespace mrmp::cli {
namespace {

/// Values of `generate map`.
struct MapOptions {
  std::string kind;
  MapGenParams params;
  std::string out;
};

/// Values of `generate scen`.
struct ScenOptions {
  std::string map;
  int agents = 0;
  std::uint64_t seed = 1;
  std::string out;
};

/// Values of `generate problem`.
struct GenProblemOptions {
  ProblemGenParams params;
  std::string bounds;
  std::string robots;
  std::string rotation;
  std::string edge_check = "midpoint";
  std::string connectivity = "on";
  std::string models_dir;
  std::string out;
};

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) out.push_back(item);
  if (!text.empty() && text.back() == ',') out.emplace_back();
  return out;
}

WorkspaceBounds parseBounds(const std::string& text) {
  const std::vector<std::string> items = splitList(text);
  std::vector<double> v;
  for (const std::string& item : items) {
    const std::optional<double> x = wholeNumber(item);
    if (!x || !std::isfinite(*x)) break;
    v.push_back(*x);
  }
  if (items.size() != 4 || v.size() != 4) {
    throw InputError("--bounds: expected min_x,min_y,max_x,max_y (4 numbers), got '" + text + "'");
  }
  WorkspaceBounds b;
  b.min_x = v[0];
  b.min_y = v[1];
  b.max_x = v[2];
  b.max_y = v[3];
  return b;
}

// The bundled robots: robots/models of the source tree the binary was built in (build/mrmp), or
// share/mrmp/robots/models of an installation.
std::filesystem::path bundledModelsDir() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  for (const fs::path& dir :
       {exe.parent_path().parent_path() / "robots" / "models",
        exe.parent_path().parent_path() / "share" / "mrmp" / "robots" / "models"}) {
    if (fs::is_directory(dir, ec)) return dir;
  }
  return {};
}

// A --robots entry: a URDF file, or the name of a bundled robot (disc for disc.urdf...).
std::string robotFile(const std::string& entry, const std::filesystem::path& models) {
  namespace fs = std::filesystem;
  if (entry.empty()) throw InputError("--robots: empty entry (expected a URDF file or a name)");
  if (fs::is_regular_file(entry)) return entry;
  std::string bundled;
  std::error_code ec;
  if (!models.empty()) {
    if (fs::is_regular_file(models / (entry + ".urdf")))
      return (models / (entry + ".urdf")).string();
    for (const auto& f : fs::directory_iterator(models, ec)) {
      if (f.path().extension() == ".urdf") {
        bundled += (bundled.empty() ? "" : ", ") + f.path().stem().string();
      }
    }
  }
  throw InputError("--robots: '" + entry + "' is neither a URDF file nor a bundled robot" +
                   (models.empty()
                        ? std::string(" (no robots/models folder found; see --models-dir)")
                        : " (bundled in " + models.string() + ": " + bundled + ")"));
}

int runProblem(const GenProblemOptions& o) {
  ProblemGenParams params = o.params;
  if (!o.bounds.empty()) params.bounds = parseBounds(o.bounds);
  const std::filesystem::path models =
      o.models_dir.empty() ? bundledModelsDir() : std::filesystem::path(o.models_dir);
  for (const std::string& entry : splitList(o.robots)) {
    params.robots.push_back(robotFile(entry, models));
  }
  if (!o.rotation.empty()) params.rotation = o.rotation == "on";
  params.edge_check = o.edge_check == "swept" ? EdgeCheck::Swept : EdgeCheck::Midpoint;
  params.connected = o.connectivity == "on";
  const GeneratedProblem problem = generateProblem(params, o.out);
  saveGeneratedProblem(problem, o.out);
  std::cout << "wrote " << problem.robots.size() << " robots of " << params.robots.size() << " type"
            << (params.robots.size() == 1 ? "" : "s") << " on "
            << std::filesystem::path(params.workspace).filename().string() << " (seed "
            << params.seed << ") to " << o.out << "\n";
  return kExitOk;
}

int runMap(const MapOptions& o) {
  MapGenParams params = o.params;
  params.kind = parseMapKind(o.kind);
  GridMap map = generateMap(params);
  const std::string generated_name = map.name();
  map.setName(std::filesystem::path(o.out).stem().string());
  saveMovingAiMap(map, o.out);
  std::cout << "wrote " << generated_name << " map (" << map.width() << "x" << map.height() << ", "
            << map.width() * map.height() - int(map.numPassable()) << " blocked cells, seed "
            << params.seed << ") to " << o.out << "\n";
  return kExitOk;
}

int runScen(const ScenOptions& o) {
  const GridMap map = loadMovingAiMap(o.map);
  const std::string map_file = std::filesystem::path(o.map).filename().string();
  Scenario scenario = generateScenario(map, map_file, o.agents, o.seed);
  scenario.file = o.out;
  saveMovingAiScenario(scenario, o.out);
  std::cout << "wrote " << scenario.entries.size() << " agents on " << map_file << " (seed "
            << o.seed << ") to " << o.out << "\n";
  return kExitOk;
}

}  // namespace

Command addGenerateCommand(CLI::App& app) {
  CLI::App* generate =
      app.add_subcommand("generate", "Generate MovingAI maps and scenarios, and robot problems");
  generate->require_subcommand(1);

  auto map_options = std::make_shared<MapOptions>();
  CLI::App* map_cmd =
      generate->add_subcommand("map", "Generate an octile .map (empty, random, room or maze)");
  map_cmd->add_option("--kind", map_options->kind, "empty | random | room | maze")->required();
  map_cmd->add_option("--width", map_options->params.width, "Columns (2..4096)")
      ->required()
      ->check(integerIn(2, 4096));
  map_cmd->add_option("--height", map_options->params.height, "Rows (2..4096)")
      ->required()
      ->check(integerIn(2, 4096));
  map_cmd
      ->add_option("--obstacles", map_options->params.obstacles_pct,
                   "random: percentage of blocked cells (0..90)")
      ->check(numberIn(0.0, 90.0))
      ->capture_default_str();
  map_cmd
      ->add_option("--room-size", map_options->params.room_size,
                   "room: inner side of a room in cells")
      ->check(integerIn(1, 4096))
      ->capture_default_str();
  map_cmd
      ->add_option("--corridor-width", map_options->params.corridor_width,
                   "maze: corridor width in cells")
      ->check(integerIn(1, 4096))
      ->capture_default_str();
  map_cmd->add_option("--seed", map_options->params.seed, "Random seed")
      ->check(nonNegativeInteger())
      ->capture_default_str();
  map_cmd->add_option("--out", map_options->out, "Output .map file")->required();

  auto scen_options = std::make_shared<ScenOptions>();
  CLI::App* scen_cmd =
      generate->add_subcommand("scen", "Generate a .scen file of random agents for a .map");
  scen_cmd->add_option("--map", scen_options->map, "Input .map file")->required();
  scen_cmd->add_option("--agents", scen_options->agents, "Number of agents (>= 1)")
      ->required()
      ->check(integerAtLeast(1));
  scen_cmd->add_option("--seed", scen_options->seed, "Random seed")
      ->check(nonNegativeInteger())
      ->capture_default_str();
  scen_cmd->add_option("--out", scen_options->out, "Output .scen file")->required();

  auto problem_options = std::make_shared<GenProblemOptions>();
  ProblemGenParams& gen = problem_options->params;
  CLI::App* problem_cmd = generate->add_subcommand(
      "problem",
      "Generate a problem file: seeded random collision-free, pairwise-separated starts and goals "
      "for a team of URDF robots (robot i has type i mod the number of types)");
  problem_cmd
      ->add_option("--workspace", gen.workspace,
                   "A MovingAI .map, or a mesh file (OBJ, STL, ...: then --bounds)")
      ->required()
      ->check(CLI::ExistingFile);
  problem_cmd->add_option("--bounds", problem_options->bounds,
                          "Mesh workspaces: the free floor min_x,min_y,max_x,max_y (walled in)");
  problem_cmd
      ->add_option("--robots", problem_options->robots,
                   "Robot types, comma-separated: URDF files or bundled names (disc, square, car, "
                   "mesh_robot: robots/models)")
      ->required();
  problem_cmd->add_option("--count", gen.count, "Robots in the team (1..100000)")
      ->required()
      ->check(integerIn(1, 100000));
  problem_cmd->add_option("--seed", gen.seed, "Random seed (also the roadmap's)")
      ->check(nonNegativeInteger())
      ->capture_default_str();
  problem_cmd->add_option("--out", problem_options->out, "Output problem file (.yaml)")->required();
  problem_cmd->add_option("--name", gen.name, "Problem name (default: workspace stem and count)");
  problem_cmd->add_option("--roadmap", gen.roadmap, "Roadmap kind: prm | prmstar | lattice")
      ->check(CLI::IsMember({"prm", "prmstar", "lattice"}))
      ->capture_default_str();
  problem_cmd->add_option("--vertices", gen.vertices, "prm/prmstar: vertices per robot type")
      ->check(integerIn(1, 100000000))
      ->capture_default_str();
  problem_cmd->add_option("--k", gen.k, "prm: nearest neighbours")
      ->check(integerIn(1, 100000))
      ->capture_default_str();
  problem_cmd->add_option("--spacing", gen.spacing, "lattice: distance between lattice points")
      ->check(numberIn(0.0, 1e6, true))
      ->capture_default_str();
  problem_cmd->add_option("--edge-check", problem_options->edge_check, "midpoint | swept")
      ->check(CLI::IsMember({"midpoint", "swept"}))
      ->capture_default_str();
  problem_cmd
      ->add_option("--rotation", problem_options->rotation,
                   "on: SE(2) with random yaws; off: R(2) (default: on, off for lattice)")
      ->check(CLI::IsMember({"on", "off"}));
  problem_cmd
      ->add_option("--connectivity", problem_options->connectivity,
                   "on: each goal reachable from its start for the robot alone (coarse-grid "
                   "check; always on for lattice)")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  problem_cmd
      ->add_option("--max-attempts", gen.max_attempts,
                   "Samples per robot before the workspace counts as too crowded")
      ->check(integerIn(1, 100000000))
      ->capture_default_str();
  problem_cmd->add_option("--models-dir", problem_options->models_dir,
                          "Folder of the bundled robots (default: robots/models of this build)");

  Command command;
  command.app = generate;
  command.run = [map_cmd, scen_cmd, problem_cmd, map_options, scen_options, problem_options]() {
    if (map_cmd->parsed()) return runMap(*map_options);
    if (scen_cmd->parsed()) return runScen(*scen_options);
    if (problem_cmd->parsed()) return runProblem(*problem_options);
    throw InputError("generate: expected 'map', 'scen' or 'problem'");
  };
  return command;
}

}  // namespace mrmp::cli
