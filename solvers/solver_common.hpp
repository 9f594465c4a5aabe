#pragma once
/// \file
/// Pieces shared by the solver implementations.

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mrmp/params.hpp"
#include "mrmp/solve_result.hpp"
#include "mrmp/solvers/sipp.hpp"
#include "mrmp/solvers/solver.hpp"
#include "mrmp/solvers/space_time_astar.hpp"
#include "mrmp/termination.hpp"

namespace mrmp {

/// The status a stopped search reports for a stop reason.
SolveStatus statusFor(StopReason reason) noexcept;

/// Per-solve state every solver needs: distance tables, one low-level search (SpaceTimeAStar or
/// Sipp, as LowLevelParams::kind says) and the stats with their timers.
///
/// The distance tables are built (or taken from the input's cache) on construction, checking
/// the input's termination: when it fires first, the remaining tables are not built, stopped()
/// says why, and every plan() reports LowLevelStatus::Stopped at once, so a solver that handles
/// a stopped low-level search (as every solver must) returns timeout or interrupted.
class SolveSession {
 public:
  SolveSession(const SolveInput& input, const LowLevelParams& low_level);

  /// Agents in the instance.
  std::size_t numAgents() const noexcept { return input_.instance.size(); }
  /// The input.
  const SolveInput& input() const noexcept { return input_; }
  /// Whether every agent's goal is reachable from its start (checked once, before search).
  /// Names the first agent that cannot reach its goal through `unreachable`. Agents whose
  /// table was not built (stopped()) count as reachable: the solve is not proven infeasible.
  bool goalsReachable(std::string* unreachable) const;
  /// Why building the distance tables stopped, or StopReason::None when they are all built.
  StopReason stopped() const noexcept { return stopped_; }
  /// Agent a's distance table; only when stopped() is StopReason::None.
  const DistanceTable& distances(AgentId a) const noexcept { return *distances_[a]; }

  /// Runs the low-level search for agent a against `table` (which must be reset to a's goal),
  /// breaking ties with `avoid` when given. Stopped without searching when stopped().
  LowLevelResult plan(AgentId a, const ConstraintTable& table,
                      const ConflictAvoidanceTable* avoid = nullptr);

  /// Times a piece of conflict detection.
  template <class F>
  auto timeConflicts(F&& f) {
    const auto t0 = std::chrono::steady_clock::now();
    auto r = f();
    stats_.conflicts_s +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  }

  /// Statistics so far.
  SolveStats& stats() noexcept { return stats_; }
  /// Finishes: fills the runtime and returns the result.
  SolveResult finish(SolveStatus status, Solution solution = {});

 private:
  const SolveInput& input_;
  LowLevelKind kind_;
  SpaceTimeAStar astar_;
  Sipp sipp_;
  DistanceCache own_cache_;
  std::vector<std::shared_ptr<const DistanceTable>> distances_;  // fewer than agents: stopped
  StopReason stopped_ = StopReason::None;
  SolveStats stats_;
  std::chrono::steady_clock::time_point start_;
};

/// Reads a low-level search kind ("astar", "sipp" or "auto"); throws InputError naming the key.
LowLevelKind parseLowLevel(const std::string& key, const std::string& value);
/// The parameter value of a low-level search kind: "astar", "sipp" or "auto".
const char* lowLevelName(LowLevelKind kind) noexcept;
/// Reads an unsigned integer parameter; throws InputError naming the key.
std::uint64_t parseUnsigned(const std::string& key, const std::string& value);
/// Reads a boolean parameter ("true/false/1/0/yes/no"); throws InputError naming the key.
bool parseBool(const std::string& key, const std::string& value);
/// Throws InputError naming the first key not in `known`, or the first key given twice.
void rejectUnknown(const std::string& solver, const ParamList& params,
                   const std::vector<std::string>& known);

}  // namespace mrmp
