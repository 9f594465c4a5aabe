#pragma once
/// \file
/// Scenes of problems and plans: what viz/scene.hpp draws, built from the library's types.

#include <cstddef>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "mrmp/envs/problem.hpp"
#include "mrmp/envs/robot_body.hpp"
#include "mrmp/geometric_model.hpp"
#include "mrmp/instance.hpp"
#include "mrmp/path.hpp"
#include "mrmp/viz/scene.hpp"

namespace mrmp::viz {

/// A robot type to draw: its roadmap and body.
struct DrawnType {
  std::shared_ptr<const Roadmap> roadmap;
  std::shared_ptr<const RobotBody> body;
  std::string name;  ///< for the legend; may be empty
};

/// What buildScene draws.
struct SceneInput {
  std::string title;
  Frame frame;
  Obstacles obstacles;
  std::vector<DrawnType> types;
  const Instance* instance = nullptr;        ///< the agents; null: the roadmaps only
  std::vector<std::uint32_t> agent_types;    ///< robot type of each agent (index into types)
  const Solution* solution = nullptr;        ///< the plan; null: the roadmaps only
  const GeometricModel* geometry = nullptr;  ///< decides the plan's conflicts
  EdgeCheck edge_check = EdgeCheck::Midpoint;
  std::size_t max_conflicts = 10000;  ///< conflict episodes listed at most
  /// Roadmaps with more undirected edges than this are not drawn (their size is still given).
  std::size_t max_roadmap_edges = std::numeric_limits<std::size_t>::max();
};

/// The scene of a setting, without agents: its workspace (workspaceDrawing: a map's blocked
/// cells with its rows downwards, or the meshes' footprints with y upwards), a roadmap and an
/// outline per robot type. Titled by the problem's name (a grid: the map's, with its resolution).
SceneInput sceneInput(const ProblemSetting& setting);

/// The scene of a built problem: sceneInput of its setting plus its agents, their geometry and
/// edge check; add a plan as `solution`.
SceneInput sceneInput(const Problem& problem);

/// Builds the scene. With a plan, each agent's path becomes its track and every conflict of the
/// plan is listed (listConflicts). Throws InputError naming the agent (and the time) for a plan
/// that does not fit the instance: a path count other than the agents', an empty path, one
/// that does not start at time 0 at the agent's start or does not end at its goal, a vertex
/// outside its roadmap, a wait of more than one timestep in one step, or a move that is not an
/// edge of its roadmap traversed in its duration.
Scene buildScene(const SceneInput& input);

}  // namespace mrmp::viz
