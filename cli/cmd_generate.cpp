// `mrmp generate map|scen`: writes generated MovingAI .map and .scen files.

#include <cstdint>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/number_checks.hpp"
#include "envs/map_generator.hpp"
#include "envs/movingai.hpp"
#include "mrmp/error.hpp"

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
  CLI::App* generate = app.add_subcommand("generate", "Generate MovingAI maps and scenarios");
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

  Command command;
  command.app = generate;
  command.run = [map_cmd, scen_cmd, map_options, scen_options]() {
    if (map_cmd->parsed()) return runMap(*map_options);
    if (scen_cmd->parsed()) return runScen(*scen_options);
    throw InputError("generate: expected 'map' or 'scen'");
  };
  return command;
}

}  // namespace mrmp::cli
