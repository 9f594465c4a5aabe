#pragma once
/// \file
/// A multi-agent planning instance: agents with their roadmaps, starts and goals.

#include <memory>
#include <string>
#include <vector>

#include "mrmp/ids.hpp"
#include "mrmp/roadmap.hpp"

namespace mrmp {

/// One agent: the roadmap it moves on (shared between agents of the same robot type), its start
/// and goal vertices.
struct Agent {
  std::shared_ptr<const Roadmap> roadmap;
  VertexId start = kNoVertex;
  VertexId goal = kNoVertex;
  std::string name;  ///< for messages; may be empty
};

/// The agents of a problem. Agents are identified by their index.
struct Instance {
  std::vector<Agent> agents;

  /// Number of agents.
  std::size_t size() const noexcept { return agents.size(); }
  /// Roadmap of agent a.
  const Roadmap& roadmap(AgentId a) const noexcept { return *agents[a].roadmap; }
  /// "agent 3" or "agent 3 (name)", for messages.
  std::string describe(AgentId a) const;
};

/// Checks the structure of an instance: every agent has a roadmap and start and goal vertices on
/// it, and no two agents on the same roadmap share a start or a goal.
/// Throws InputError naming the agent(s).
void checkInstance(const Instance& instance);

}  // namespace mrmp
