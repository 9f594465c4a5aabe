#include "mrmp/instance.hpp"

#include <unordered_map>

#include "mrmp/error.hpp"

namespace mrmp {

std::string Instance::describe(AgentId a) const {
  std::string s = "agent " + std::to_string(a);
  if (a < agents.size() && !agents[a].name.empty()) s += " (" + agents[a].name + ")";
  return s;
}

void checkInstance(const Instance& instance) {
  struct Key {
    const Roadmap* roadmap;
    VertexId v;
    bool operator==(const Key& o) const { return roadmap == o.roadmap && v == o.v; }
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      return std::hash<const void*>()(k.roadmap) ^ (std::size_t(k.v) * 0x9E3779B97F4A7C15ull);
    }
  };
  std::unordered_map<Key, AgentId, KeyHash> starts, goals;
  for (AgentId a = 0; a < instance.size(); ++a) {
    const Agent& ag = instance.agents[a];
    if (!ag.roadmap) throw InputError(instance.describe(a) + " has no roadmap");
    const auto n = ag.roadmap->numVertices();
    if (ag.start >= n) throw InputError(instance.describe(a) + ": start is not a roadmap vertex");
    if (ag.goal >= n) throw InputError(instance.describe(a) + ": goal is not a roadmap vertex");
    auto [si, snew] = starts.emplace(Key{ag.roadmap.get(), ag.start}, a);
    if (!snew) {
      throw InputError(instance.describe(si->second) + " and " + instance.describe(a) +
                       " have the same start");
    }
    auto [gi, gnew] = goals.emplace(Key{ag.roadmap.get(), ag.goal}, a);
    if (!gnew) {
      throw InputError(instance.describe(gi->second) + " and " + instance.describe(a) +
                       " have the same goal");
    }
  }
}

}  // namespace mrmp
