#pragma once
/// \file
/// Runs a sweep: every instance in its own child process, in parallel, resumable, sharded.

#include <atomic>
#include <cstddef>
#include <functional>
#include <string>

#include "mrmp/experiments/provenance.hpp"
#include "mrmp/experiments/series_schedule.hpp"
#include "mrmp/experiments/sweep_config.hpp"

namespace mrmp {

/// Counters of a running sweep.
struct SweepProgress {
  std::size_t series = 0;   ///< series of this shard
  std::size_t done = 0;     ///< instances run (rows written) by this run
  std::size_t solved = 0;   ///< of which solved
  std::size_t failed = 0;   ///< of which not solved (any other status)
  std::size_t skipped = 0;  ///< instances of this shard found in results.csv at start
  /// Series that stopped short of their agent counts because the scenario has fewer agents
  /// (each also reported through on_note).
  std::size_t capped = 0;
  /// Conflict tables of robot problems built by this run: one per (problem, representation)
  /// with series to run, shared by all their instances.
  std::size_t conflict_tables = 0;
  std::size_t running = 0;  ///< instances running now
  std::size_t planned = 0;  ///< done + running + the instances known to be scheduled next
  double elapsed_s = 0.0;   ///< since the sweep started

  /// Seconds left at the pace so far for the instances known now (a lower bound, as every
  /// success of an until-first-failure series schedules one more), or -1 before any finished.
  double etaSeconds() const;
};

/// How runSweep runs.
struct SweepOptions {
  std::string out_dir;                      ///< results.csv and maps.csv go here (created)
  int jobs = 1;                             ///< instances run at once (>= 1)
  Shard shard;                              ///< the slice of the series to run
  const std::atomic<bool>* stop = nullptr;  ///< when set: kill the children and return
  Provenance provenance;                    ///< recorded in every row
  /// Called after every change and at least every 250 ms.
  std::function<void(const SweepProgress&)> on_progress;
  /// Called with a one-line note: an instance's error message, an invalid solution, a series
  /// stopped by its scenario's agent count...
  std::function<void(const std::string&)> on_note;
};

/// What runSweep did.
struct SweepOutcome {
  SweepProgress progress;    ///< the final counters
  bool interrupted = false;  ///< stopped by the stop flag before the end
  std::string results_file;  ///< DIR/results.csv
};

/// Runs the series of `options.shard` of `config`, appending one row per instance to
/// DIR/results.csv and listing the maps in DIR/maps.csv (map_name,map_file,footprint, for the
/// report's vertex counts).
///
/// The parent builds the ProblemSetting of a (map, resolution) once, keeps it while series on it
/// remain, and computes the distance tables of the agents' goals before forking (within a
/// budget of a quarter of the memory limit), so children share roadmap and heuristics through
/// copy-on-write. For robot problems it builds, once per (problem, representation), the
/// setting with every robot of the problem and the conflict tables of its robot types
/// (buildSharedProblem), shared likewise by every instance, agent count, solver and seed of it;
/// a problem or representation that cannot be built gives `error` rows naming why. Generated
/// problems are written to DIR/problems/<name>-<seed>.yaml first. Each instance runs in a child
/// with RLIMIT_AS = memory_limit_mb and the time limit as its Termination; a child still running at
/// 2 x time_limit + 5 s is killed (SIGKILL). Rows record crash (a signal), killed (overran),
/// out_of_memory (std::bad_alloc, or a SIGKILL we did not send: the kernel's OOM killer) and error
/// (the instance cannot be built); the sweep goes on. Instances already in results.csv are skipped,
/// and until-first-failure series resume after their last solved count. On the stop flag, running
/// children are killed and their instances left unrecorded, so a rerun runs them. Throws InputError
/// for unreadable maps or scenarios and an unwritable output folder.
SweepOutcome runSweep(const SweepConfig& config, const SweepOptions& options);

}  // namespace mrmp
