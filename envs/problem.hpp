#pragma once
/// \file
/// One problem model for every representation: a ProblemSpec (envs/problem_spec.hpp) is built
/// into a ProblemSetting (workspace, robot types with their bodies and roadmaps: everything that
/// does not depend on which agents run) and then into Problems (a setting plus agents, their
/// conflict checker and geometric model). Many problems share one setting: a sweep builds the
/// setting of a (problem, representation) once and the instances of its first k agents from it.
///
/// Grid roadmaps are the study's hybrid grid roadmap with the LatticeConflictChecker; PRM, PRM*
/// and lattice roadmaps use the RoadmapConflictChecker (tables for any roadmaps).

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "mrmp/conflict_checker.hpp"
#include "mrmp/envs/movingai.hpp"
#include "mrmp/envs/problem_spec.hpp"
#include "mrmp/envs/robot_body.hpp"
#include "mrmp/envs/workspace.hpp"
#include "mrmp/geometric_model.hpp"
#include "mrmp/grid_map.hpp"
#include "mrmp/instance.hpp"
#include "mrmp/roadmaps/build_budget.hpp"
#include "mrmp/roadmaps/hybrid_grid_roadmap.hpp"
#include "mrmp/termination.hpp"

namespace mrmp {

/// How buildSetting and buildProblem build.
struct BuildOptions {
  BuildBudget budget;  ///< roadmap and conflict-table sizes, checked before building (BudgetError)
  /// Checked while roadmaps, components and conflict tables are built (may be null); when it
  /// says stop, the build throws Interrupted naming the step.
  const Termination* termination = nullptr;
  /// buildProblem: the conflict checker to use instead of building one, shared with the caller
  /// (null: build one). Its agent a must be of the robot type of the problem's agent a, as for a
  /// checker built for a team whose first robots are the problem's (RoadmapConflictChecker's
  /// tables depend on the types only). A sweep builds the tables of a (problem, representation)
  /// once and shares them with every instance of its first k robots; the problem's
  /// representation.conflict_table_s stays 0 then.
  std::shared_ptr<const ConflictChecker> conflicts;
};

/// What a problem plans on, as results record it.
struct Representation {
  RoadmapKind kind = RoadmapKind::Grid;                     ///< the roadmap kind
  std::vector<std::pair<std::string, std::string>> params;  ///< its parameters, as text
  std::size_t vertices = 0;       ///< roadmap vertices, summed over the robot types
  std::size_t edges = 0;          ///< roadmap edges, summed over the robot types
  double roadmap_s = 0.0;         ///< seconds spent building the roadmaps (and their components)
  double conflict_table_s = 0.0;  ///< seconds spent building the conflict checker
};

/// A robot type of a setting: its body and its roadmap.
struct RobotType {
  RobotSpec model;                         ///< the model the type's robots share
  std::shared_ptr<const RobotBody> body;   ///< geometric model of the robot
  std::shared_ptr<const Roadmap> roadmap;  ///< the roadmap every robot of the type plans on
  std::vector<std::uint32_t> component;    ///< connected component of each roadmap vertex
  /// prm/prmstar: the starts and goals the roadmap was built with; vertex j is placed[j], the
  /// start of a robot at an even j and its goal at j + 1.
  std::vector<std::vector<double>> placed;
};

/// The agent-independent part of a problem, shared by the problems built on it.
struct ProblemSetting {
  ProblemSpec spec;     ///< the spec it was built from (its agents: those placed in the roadmaps)
  Workspace workspace;  ///< obstacles and bounds
  std::shared_ptr<const GridMap> map;      ///< the MovingAI map of a map workspace, else null
  std::optional<HybridGridRoadmap> grid;   ///< grid roadmaps: the lattice bookkeeping
  std::vector<RobotType> types;            ///< robot types, each with its roadmap
  std::array<double, 2> lattice_origin{};  ///< lattice roadmaps: world (x, y) of point (0, 0)
  Representation representation;           ///< the roadmaps (conflict_table_s stays 0)
  double cost_unit = 1.0;  ///< timesteps per reported cost unit: r for grid roadmaps, else 1

  /// The index in `types` of `model`, or -1.
  int typeOf(const RobotSpec& model) const;
};

/// A problem: a setting, agents with their starts and goals, and their conflict model.
struct Problem {
  std::string name;                                      ///< the problem's (or map's) name
  std::shared_ptr<const ProblemSetting> setting;         ///< null until built
  std::vector<AgentSpec> agents;                         ///< the agents, in id order
  Instance instance;                                     ///< one agent per AgentSpec
  std::vector<std::shared_ptr<const RobotBody>> bodies;  ///< per agent
  std::unique_ptr<ConflictChecker> conflicts;            ///< conflicts between the agents
  std::unique_ptr<GeometricModel> geometry;              ///< for validateSolution
  EdgeCheck edge_check = EdgeCheck::Midpoint;            ///< motion conflicts
  CollisionTolerances tolerances;                        ///< clearances of the bodies
  double cost_unit = 1.0;         ///< timesteps per reported cost unit (r for grid roadmaps)
  Representation representation;  ///< the setting's, with the conflict table's build time

  /// Whether it has been built.
  bool built() const noexcept { return setting != nullptr; }
};

/// How a MovingAI map is turned into a roadmap and a conflict model (the command line's and the
/// sweeps' grid options).
struct GridSettings {
  int resolution = 1;                          ///< lattice points per cell
  double footprint = 0.5;                      ///< side of the square robot (cells)
  EdgeCheck edge_check = EdgeCheck::Midpoint;  ///< motion conflicts: midpoints or swept
  CollisionTolerances tolerances;              ///< clearances of the square robot
  BuildBudget budget;  ///< size of the roadmap, checked before it is built (BudgetError)
};

/// The first `agents` agents of `scenario` on `map`, square robots of side `footprint`. Throws
/// ParseError as movingAiSpec.
std::vector<AgentSpec> movingAiAgents(const Scenario& scenario, const GridMap& map, int agents,
                                      double footprint);

/// The spec of the first `agents` agents of `scenario` on `map` (`map_file` names the map in
/// messages and may be empty). Throws ParseError naming the scenario file and line for a
/// blocked or off-map start or goal, duplicate starts or goals, a scenario for a map of another
/// size, and too few agents (see scenarioAgents). `agents` 0 gives a spec without agents, for a
/// setting shared by many scenarios.
ProblemSpec movingAiSpec(std::shared_ptr<const GridMap> map, const std::string& map_file,
                         const Scenario& scenario, int agents, const GridSettings& settings);

/// The grid setting of `map` (hybrid grid roadmap of `settings`, its square robot, blocked cells
/// as boxes), shared by the instances of any scenario on it: a sweep builds it once per (map,
/// resolution). Throws BudgetError (before building) over `settings.budget`, Interrupted when
/// `termination` (may be null) says stop.
std::shared_ptr<const ProblemSetting> buildGridSetting(GridMap map, const GridSettings& settings,
                                                       const Termination* termination = nullptr);

/// The problem of the first `agents` agents of `scenario` on a grid `setting`. Throws ParseError
/// naming the scenario file and line (see movingAiSpec and buildProblem), Interrupted when
/// `termination` (may be null) says stop while the conflict checker is built.
Problem buildGridProblem(std::shared_ptr<const ProblemSetting> setting, const Scenario& scenario,
                         int agents, const Termination* termination = nullptr);

/// Loads the map and scenario files and returns movingAiSpec of them. Throws ParseError for
/// malformed files.
ProblemSpec movingAiSpec(const std::string& map_file, const std::string& scen_file, int agents,
                         const GridSettings& settings);

/// Builds the workspace, the robot types' bodies and roadmaps of `spec`, with every start and
/// goal of `spec.agents` placed in prm/prmstar roadmaps. Throws BudgetError (before building)
/// for roadmaps predicted over `options.budget`, naming the problem file and line of the key
/// (or the map file); InputError naming the agent (file and line) for a start or goal that
/// collides with an obstacle, lies outside the workspace or is not a lattice point; InputError
/// for a spec whose robots do not fit its roadmap kind (grid: square robots of the roadmap's
/// footprint; others: URDF robots); Interrupted when `options.termination` says stop.
std::shared_ptr<const ProblemSetting> buildSetting(const ProblemSpec& spec,
                                                   const BuildOptions& options = {});

/// The problem of `agents` (a team whose robots are types of `setting`; on prm/prmstar
/// roadmaps, starts and goals the setting was built with) on `setting`. Throws, naming the
/// agent: ParseError (scenario file and line) on grid roadmaps for a start or goal that is not
/// on the roadmap or a goal unreachable from its start; InputError (file and line) on other
/// roadmaps for a goal the roadmap does not connect to its start, and for two robots colliding
/// at their starts or at their goals. BudgetError for conflict tables over the budget,
/// Interrupted when `options.termination` says stop while the conflict checker is built.
Problem buildProblem(std::shared_ptr<const ProblemSetting> setting,
                     const std::vector<AgentSpec>& agents, const BuildOptions& options = {});

/// buildProblem(buildSetting(spec), spec.agents): the whole problem of a spec.
Problem buildProblem(const ProblemSpec& spec, const BuildOptions& options = {});

/// Reads a problem file (parseProblemFile, envs/problem_file.hpp) and builds it.
Problem loadProblemFile(const std::string& problem_file, const BuildOptions& options = {});

/// Loads MovingAI map and scenario files and builds the problem of the first `agents` agents
/// on the grid roadmap of `settings` (its budget applies). A BudgetError names the map file.
Problem loadMovingAiProblem(const std::string& map_file, const std::string& scen_file, int agents,
                            const GridSettings& settings, const Termination* termination = nullptr);

}  // namespace mrmp
