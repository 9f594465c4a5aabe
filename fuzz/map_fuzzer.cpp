// Fuzz target: MovingAI .map files (loadMovingAiMap). A parsed map must match the file cell by
// cell (an independent reading of the rows) and survive a save/load round trip.

#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "mrmp/envs/movingai.hpp"
#include "fuzz_support.hpp"

namespace {

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    out.push_back(line);
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mrmp;
  const std::string path = fuzz::writeInput("input.map", data, size);
  GridMap map;
  if (!fuzz::loads([&] { map = loadMovingAiMap(path); }, path)) return 0;

  fuzz::check(map.width() > 0 && map.height() > 0, "a map of positive size");
  const auto rows = lines(std::string(reinterpret_cast<const char*>(data), size));
  fuzz::check(rows.size() >= 4 + std::size_t(map.height()), "height rows after the header");
  std::size_t passable = 0;
  for (int y = 0; y < map.height(); ++y) {
    const std::string& row = rows[4 + std::size_t(y)];
    fuzz::check(row.size() == std::size_t(map.width()), "every row has width cells");
    for (int x = 0; x < map.width(); ++x) {
      const char c = row[std::size_t(x)];
      const bool open = c == '.' || c == 'G' || c == 'S';
      fuzz::check(open || c == '@' || c == 'O' || c == 'T' || c == 'W', "known cell characters");
      fuzz::check(map.passable(x, y) == open, "cells as in the file");
      passable += open;
    }
  }
  fuzz::check(map.numPassable() == passable, "numPassable counts the passable cells");
  fuzz::check(map.name() == "input", "the map is named after its file");

  const std::string copy = (fuzz::workDir() / "copy.map").string();
  saveMovingAiMap(map, copy);
  const GridMap again = loadMovingAiMap(copy);
  fuzz::check(again.width() == map.width() && again.height() == map.height(), "round trip size");
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      fuzz::check(again.blocked(x, y) == map.blocked(x, y), "round trip cells");
    }
  }
  return 0;
}
