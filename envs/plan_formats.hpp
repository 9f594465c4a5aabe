#pragma once
/// \file
/// Plans in the text formats of other MAPF tools, next to our JSON (envs/plan_io.hpp):
///
/// - **paths**: the `--outputPaths` file of CBSH2-RTC and EECBS, one line per agent in agent
///   order, each position `(row,col)` followed by `->`, one position per timestep from time 0 to
///   the agent's arrival at its goal:
///
///       Agent 0: (0,0)->(0,1)->(1,1)->
///       Agent 1: (3,2)->(2,2)->
///
/// - **visualizer**: the result file of Kei18's mapf-visualizer (as LaCAM and PIBT write it): a
///   header of `key=value` lines (`agents=`, `map_file=`, `solver=`, `solved=`, `soc=`,
///   `makespan=`, `comp_time=` in ms, `starts=`, `goals=`), then `solution=` and one line per
///   timestep from 0 to the makespan with every agent's position `(x,y),` in agent order:
///
///       0:(0,0),(2,3),
///       1:(1,0),(2,2),
///
/// Rows are y and columns x, (0,0) is the top-left cell. Both formats hold one vertex per
/// timestep, so they need grid roadmaps: every agent's roadmap a lattice (Roadmap::lattice())
/// with one-timestep edges, as the hybrid grid roadmap is. At resolution r = 1 a position is a
/// map cell. At r > 1 it is a point of the hybrid grid's lattice, column ix and row iy, the centre
/// of cell (x, y) being point (x r, y r); the visualizer file then also carries `resolution=r`.
/// Other tools read such a file against a map r times finer than ours ((W-1) r + 1 columns),
/// not against the map file it names; mrmp reads it back at the same -r.

#include <optional>
#include <string>

#include "mrmp/instance.hpp"
#include "mrmp/path.hpp"

namespace mrmp {

/// The plan file formats mrmp reads and writes.
enum class PlanFormat {
  Json,        ///< ours (plan_io.hpp)
  Paths,       ///< CBSH2-RTC / EECBS --outputPaths
  Visualizer,  ///< Kei18's mapf-visualizer result file
};

/// "json", "paths" or "visualizer".
const char* toString(PlanFormat format);

/// The format named `name` ("json", "paths", "visualizer"). Throws InputError otherwise.
PlanFormat parsePlanFormat(const std::string& name);

/// The format of the plan file at `path`, from its first non-blank line: '{' is JSON, "Agent " a
/// paths file, "key=" or "0:(" a visualizer file. Throws ParseError naming the file (and the
/// line) when it cannot be read or is none of them.
PlanFormat detectPlanFormat(const std::string& path);

/// What a visualizer file records besides the positions, and what a reader checks.
struct PlanFileContext {
  std::string map_file;       ///< the map's file name (written without folders; empty: none)
  std::string solver;         ///< solver name, written as solver=
  double comp_time_ms = 0.0;  ///< written as comp_time=
  int resolution = 1;         ///< r of the hybrid grid (written as resolution= when > 1)
};

/// Writes `solution` as a CBSH2-RTC/EECBS paths file. Throws InputError for roadmaps that are not
/// grids (see above) and when the file cannot be written.
void savePathsPlan(const Instance& instance, const Solution& solution, const std::string& path);

/// Writes `solution` as a mapf-visualizer result file. Throws InputError for roadmaps that are
/// not grids and when the file cannot be written.
void saveVisualizerPlan(const Instance& instance, const Solution& solution,
                        const PlanFileContext& context, const std::string& path);

/// Reads a paths file. Throws ParseError naming the file and line for a line that is not
/// `Agent <id>: (row,col)->...`, an agent id outside the instance or given twice, a number that
/// is not a plain non-negative integer, a position off the lattice or not a roadmap vertex (a
/// blocked cell); and naming the file for an agent without a line or for non-grid roadmaps.
/// Start, goal, moves and conflicts are left to validateSolution.
Solution loadPathsPlan(const Instance& instance, const std::string& path);

/// Reads a visualizer file (with or without its header; an orientation in a position, as in
/// `(1,0,X_PLUS)`, is ignored). Throws ParseError naming the file and line for a malformed line,
/// `agents=` other than the instance's count, `solved=0`, `map_file=` naming another map than
/// `context.map_file` (compared by file name without extension, when both are given),
/// `resolution=` other than `context.resolution`, `starts=`/`goals=` that are not the instance's,
/// a timestep out of order (0, 1, 2, ...), a timestep line without exactly one position per
/// agent, and positions off the lattice or not roadmap vertices; and naming the file when it has
/// no timestep line or the roadmaps are not grids.
Solution loadVisualizerPlan(const Instance& instance, const std::string& path,
                            const PlanFileContext& context = {});

/// Reads a plan file in `format`, or in the format detectPlanFormat finds when none is given.
Solution loadPlanFile(const Instance& instance, const std::string& path,
                      std::optional<PlanFormat> format, const PlanFileContext& context = {});

}  // namespace mrmp
