#pragma once
/// \file
/// The series of a sweep and which agent counts each runs next.
///
/// A series is one (map, resolution, scenario, solver with its parameters, seed), or one
/// (problem, representation, solver with its parameters, seed); it runs the sweep's agent counts.
/// Under the study's protocol (until_failure) a count is scheduled only after the previous one
/// solved; explicit lists run every count independently.

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "mrmp/experiments/sweep_config.hpp"

namespace mrmp {

/// One series of a sweep.
struct Series {
  std::string map_name;       ///< file stem of the map
  std::string map_file;       ///< the .map file
  int resolution = 1;         ///< lattice points per cell
  int scenario = 1;           ///< scenario id
  std::string scenario_file;  ///< <dir>/<map>-random-<id>.scen
  std::string solver;         ///< registry name
  ParamList params;           ///< every parameter in effect (defaults included, seed set)
  std::string params_text;    ///< `params` as "k=v;k=v" (the results' params column)
  std::uint64_t seed = 1;     ///< the sweep seed (recorded for every solver)
  /// Robot problems: the index in SweepConfig::problems (map_name is its name, scenario its id,
  /// map_file and scenario_file its file); -1 for a MovingAI map.
  int problem = -1;
  /// Robot problems: the representation (its kind, parameters); maps: grid at `resolution`.
  RoadmapVariant roadmap{RoadmapKind::Grid};

  /// The identity of the series in results files: map|resolution|scenario|solver|params|seed,
  /// then |roadmap|roadmap_params for representations other than grid.
  std::string key() const;
};

/// The series key of an instance row (same format as Series::key); `roadmap` empty or "grid"
/// adds nothing (rows of grid sweeps, old results files).
std::string seriesKey(const std::string& map_name, int resolution, int scenario,
                      const std::string& algorithm, const std::string& params_text,
                      std::uint64_t seed, const std::string& roadmap = {},
                      const std::string& roadmap_params = {});

/// `params` as "k=v;k=v".
std::string formatParams(const ParamList& params);

/// Every series of `config`: the maps' sorted by map name, resolution, scenario id, solver (in
/// file order) and seed; then the problems' by problem (name, id), representation (in file
/// order), solver and seed. Solver parameters are completed with the solver's defaults.
std::vector<Series> planSeries(const SweepConfig& config);

/// A 1-based slice I of N.
struct Shard {
  int index = 1;  ///< I, 1..count
  int count = 1;  ///< N >= 1
};

/// Parses "I/N" with 1 <= I <= N. Throws InputError otherwise.
Shard parseShard(const std::string& text);

/// The series of `shard`: those whose position in `series` is (index - 1) modulo count. Whole
/// series go to one shard, so results do not depend on timing; shards partition the series.
std::vector<Series> shardSeries(const std::vector<Series>& series, const Shard& shard);

/// Outcomes known for a series: agent count -> solved.
using SeriesOutcomes = std::map<int, bool>;

/// The counts of a series that can start now, given its known `outcomes`, the counts `running`
/// and `available` (the scenario's number of agents; larger counts are never scheduled).
/// until_failure: the first count of start, start + step, ... without an outcome, none while
/// one runs or once a count failed; explicit list: every listed count not run nor running.
std::vector<int> runnableCounts(const AgentSchedule& schedule, const SeriesOutcomes& outcomes,
                                const std::set<int>& running, int available);

/// The counts a series skips because its scenario has only `available` agents: the listed counts
/// above it (explicit list), or the next count of start, start + step, ... (within max) once
/// every count up to `available` solved (until_failure). Empty when the scenario is not what
/// stops the series.
std::vector<int> countsBeyondScenario(const AgentSchedule& schedule, const SeriesOutcomes& outcomes,
                                      int available);

/// Whether nothing more is to run in a series (no runnable count and none running).
bool seriesFinished(const AgentSchedule& schedule, const SeriesOutcomes& outcomes,
                    const std::set<int>& running, int available);

}  // namespace mrmp
