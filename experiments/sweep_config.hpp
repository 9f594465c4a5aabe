#pragma once
/// \file
/// The sweep file: which maps, scenarios, resolutions, solvers and agent counts an experiment
/// runs, and under which limits (the founding study's protocol as data).

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "mrmp/envs/problem_generator.hpp"
#include "mrmp/envs/problem_spec.hpp"
#include "mrmp/geometric_model.hpp"
#include "mrmp/params.hpp"

namespace mrmp {

/// The solver name of the advised choice: each instance runs CBS or CBSw/P as the solver advice
/// (analysis/advice.hpp) picks for its map, resolution and agents. Its parameters: `prefer`
/// (complete or fast, the flowchart's preference; default complete) and `model` (a learned
/// model file, used instead of the flowchart).
inline constexpr const char* kAutoSolver = "auto";

/// The item an `auto` row adds to its params to record the solver that ran: "chosen=<name>".
std::string autoChoiceParam(const std::string& solver);

/// `params_text` ("k=v;k=v") without its "chosen=..." item: the params of an `auto` row's series.
std::string withoutAutoChoice(const std::string& params_text);

/// A solver of the sweep: a registry name and the parameters set in the sweep file.
struct SolverSpec {
  std::string name;  ///< registry name (cbs, cbswp, pbs, pp) or kAutoSolver
  ParamList params;  ///< parameters as written in the sweep file (the seed is added per series)
  bool takes_seed = false;  ///< whether the solver has a "seed" parameter
};

/// Which agent counts a series (map, resolution, scenario, solver, seed) runs.
struct AgentSchedule {
  /// true: start, start + step, ... up to `max` until the first count not solved (the study's
  /// protocol); false: every count of `counts`.
  bool until_failure = true;
  int start = 4;            ///< first count (until_failure)
  int step = 4;             ///< increment (until_failure)
  int max = 0;              ///< largest count, 0 for no bound (until_failure)
  std::vector<int> counts;  ///< the explicit counts (!until_failure), in file order
};

/// One value of the representation axis (`roadmaps:`): a roadmap kind and its parameters. A
/// problem's roadmap part (kind, vertices, k, seed, spacing) is replaced by it; its robots,
/// workspace, edge check, speeds, max_edge_length and lattice origin are kept.
struct RoadmapVariant {
  RoadmapKind kind = RoadmapKind::Prm;  ///< prm, prm_star or lattice (grid goes to resolutions)
  int resolution = 1;            ///< lattice: points per unit length (spacing 1 / resolution)
  std::uint64_t vertices = 200;  ///< prm, prm_star: vertices per robot type
  unsigned k = 10;               ///< prm: nearest neighbours
  std::uint64_t seed = 1;        ///< prm, prm_star: the sampler's seed
  int line = 0;                  ///< line of the value in the sweep file

  /// The results' roadmap column: grid, prm, prm_star or lattice.
  std::string kindName() const;
  /// The results' roadmap_params column: "resolution=R" (grid, lattice), "vertices=V;k=K;seed=S"
  /// (prm) or "vertices=V;seed=S" (prm_star).
  std::string paramsText() const;
  /// The roadmap spec of `base` (a problem file's) with this variant's kind and values.
  RoadmapSpec apply(const RoadmapSpec& base) const;
};

/// The results' roadmap column of `kind`: grid, prm, prm_star or lattice.
std::string roadmapKindName(RoadmapKind kind);

/// A problem of the sweep: a problem file (or one generated from a generator block), whose first
/// k robots are the agents of an instance with k agents.
struct ProblemEntry {
  std::string name;             ///< the results' map_name: the file's stem, or `<generator name>`
  std::string file;             ///< the problem file (generated problems: written at run time)
  int id = 1;                   ///< the results' scenario column: 1, or the generator's seed
  int robots = 0;               ///< robots in the problem
  bool rotation = false;        ///< SE(2) configurations (lattices need R2 problems)
  bool mesh_workspace = false;  ///< meshes within bounds (else a MovingAI map)
  /// Generated problems: the generator's parameters (their seed set); the runner writes the
  /// problem to DIR/problems/<name>-<id>.yaml and reads it back.
  std::optional<ProblemGenParams> generator;
};

struct SweepConfig;

/// The spec of `problem`: its file parsed, or, for a generated problem, the problem generated
/// (with every start and goal on the lattice of every lattice resolution of `config`) into
/// `out_dir`/problems/<name>-<seed>.yaml and read back. Throws InputError / ParseError as the
/// generator and parseProblemFile do.
ProblemSpec loadSweepProblem(const SweepConfig& config, const ProblemEntry& problem,
                             const std::string& out_dir);

/// A parsed and checked sweep file. Every path is absolute or relative to the working directory.
struct SweepConfig {
  std::string source;                    ///< the sweep file
  std::string name;                      ///< `name:`, default the file's stem
  std::vector<std::string> maps;         ///< .map files, sorted by map name (file stem)
  std::string scenario_dir;              ///< folder of <map>-random-<id>.scen
  std::vector<int> scenario_ids;         ///< scenario ids, ascending
  std::vector<int> resolutions;          ///< grid resolutions of the maps, ascending
  std::vector<ProblemEntry> problems;    ///< problems, sorted by name and id
  std::vector<RoadmapVariant> roadmaps;  ///< representations of the problems, in file order
  std::vector<SolverSpec> solvers;       ///< in file order
  AgentSchedule agents;                  ///< agent counts of every series
  double time_limit_s = 0.0;             ///< per instance
  std::size_t memory_limit_mb = 4096;    ///< per instance (address space of its process)
  std::vector<std::uint64_t> seeds{1};   ///< one series per seed
  EdgeCheck edge_check = EdgeCheck::Midpoint;
  double footprint = 0.5;           ///< side of the square robot, in cells
  std::set<std::string> variables;  ///< the ${NAME} variables the file uses

  /// The scenario file of `map_name` and `id`: <scenario_dir>/<map_name>-random-<id>.scen.
  std::string scenarioFile(const std::string& map_name, int id) const;
};

/// Looks up a ${NAME} variable: its value, or nullopt when undefined.
using VariableLookup = std::function<std::optional<std::string>(const std::string& name)>;

/// The process environment as a VariableLookup.
VariableLookup environmentVariables();

/// Parses `yaml` (the text of sweep file `source`). Relative paths resolve against `base_dir`.
/// Strings in `maps` and `scenarios.dir` may use ${NAME} or ${NAME:-default}, expanded through
/// `variables`. Checks everything up front: every map, scenario file, solver name and solver
/// parameter must exist, every scenario file must parse and name its map in every line
/// (checkScenarioMap), and the name (`name:` or the file's stem) must be usable as a folder name:
/// letters, digits, '-', '_', '.', not starting with '.' or '-' (no '/', "..", absolute paths).
/// Robot problems (`problems:`, files parsed up front) run on the `roadmaps:` of kind prm,
/// prm_star and lattice; grid entries of `roadmaps:` are the maps' resolutions. Throws
/// ParseError naming the file, line and key for any unknown key, missing key or bad value (the
/// scenario file and its line for a bad scenario, the problem file and its line for a bad
/// problem), and for bad combinations: grid roadmaps without maps, other kinds without problems,
/// lattices for SE(2) problems, `auto` with problems.
SweepConfig parseSweepConfig(const std::string& yaml, const std::string& source,
                             const std::string& base_dir, const VariableLookup& variables);

/// Reads and parses sweep file `path` (relative paths resolve against its folder).
SweepConfig loadSweepConfig(const std::string& path, const VariableLookup& variables);

}  // namespace mrmp
