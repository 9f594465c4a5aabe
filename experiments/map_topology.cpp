#include "mrmp/experiments/map_topology.hpp"

#include <utility>

namespace mrmp {
namespace {

bool startsWith(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

}  // namespace

std::string topologyGroup(const std::string& map_name) {
  static const std::pair<const char*, const char*> kStudy[] = {
      {"empty-8-8", "empty"},
      {"empty-16-16", "empty"},
      {"empty-32-32", "empty"},
      {"empty-48-48", "empty"},
      {"random-32-32-10", "random"},
      {"random-32-32-20", "random"},
      {"random-64-64-10", "random"},
      {"random-64-64-20", "random"},
      {"room-32-32-4", "narrow"},
      {"room-64-64-8", "narrow"},
      {"room-64-64-16", "narrow"},
      {"maze-32-32-2", "narrow"},
      {"maze-32-32-4", "narrow"},
      {"maze-128-128-2", "narrow"},
      {"maze-128-128-10", "narrow"},
      {"Berlin_1_256", "cities"},
      {"Boston_0_256", "cities"},
      {"Paris_1_256", "cities"},
      {"den312d", "games"},
      {"den520d", "games"},
      {"brc202d", "games"},
      {"ht_chantry", "games"},
      {"ht_mansion_n", "games"},
      {"lak303d", "games"},
      {"lt_gallowstemplar_n", "games"},
      {"ost003d", "games"},
      {"w_woundedcoast", "games"},
  };
  for (const auto& [name, group] : kStudy) {
    if (map_name == name) return group;
  }
  if (startsWith(map_name, "empty-")) return "empty";
  if (startsWith(map_name, "random-")) return "random";
  if (startsWith(map_name, "room-") || startsWith(map_name, "maze-")) return "narrow";
  return "other";
}

const std::vector<std::string>& topologyGroups() {
  static const std::vector<std::string> kGroups = {"empty",  "random", "narrow",
                                                   "cities", "games",  "other"};
  return kGroups;
}

}  // namespace mrmp
