#pragma once
/// \file
/// The founding study's topology groups of the MovingAI maps.

#include <string>
#include <vector>

namespace mrmp {

/// The group of `map_name`: "empty", "random", "narrow" (room and maze), "cities" or "games"
/// for the study's 27 maps; other maps by name prefix (empty-, random-, room- or maze-), else
/// "other".
std::string topologyGroup(const std::string& map_name);

/// Every group, in the study's order: empty, random, narrow, cities, games, other.
const std::vector<std::string>& topologyGroups();

}  // namespace mrmp
