// Generates a map and a scenario, writes and reads them back with mrmp::movingai alone.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "mrmp/envs/map_generator.hpp"
#include "mrmp/envs/movingai.hpp"

int main() {
  mrmp::MapGenParams params;
  params.kind = mrmp::MapKind::Room;
  params.width = params.height = 24;
  params.seed = 5;
  const mrmp::GridMap map = mrmp::generateMap(params);
  const auto dir = std::filesystem::temp_directory_path();
  const std::string file = (dir / "layering_movingai_only.map").string();
  mrmp::saveMovingAiMap(map, file);
  const mrmp::GridMap back = mrmp::loadMovingAiMap(file);
  std::filesystem::remove(file);
  if (back.width() != map.width() || back.height() != map.height()) {
    std::cerr << "map changed on the way through the file\n";
    return 1;
  }
  const mrmp::Scenario scen = mrmp::generateScenario(map, "layering_movingai_only.map", 10, 5);
  std::cout << "map " << back.width() << "x" << back.height() << ", " << scen.entries.size()
            << " agents\n";
  return scen.entries.size() == 10 ? 0 : 1;
}
