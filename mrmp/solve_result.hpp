#pragma once
/// \file
/// What a solve returns.

#include <cstdint>
#include <string>

#include "mrmp/path.hpp"

namespace mrmp {

/// Outcome of a solve.
enum class SolveStatus : std::uint8_t {
  Solved,       ///< a conflict-free solution was found
  Timeout,      ///< the deadline passed first
  Infeasible,   ///< no solution exists: proven (a goal unreachable from its start, or a complete
                ///< solver's finished search)
  NodeLimit,    ///< the high-level node limit was reached
  Interrupted,  ///< the stop flag was set
  Exhausted,    ///< an incomplete solver searched everything it can and found no solution (one
                ///< may still exist); also a complete solver whose low-level searches were cut
                ///< by an expansion limit
};

/// "solved", "timeout", "infeasible", "node_limit", "interrupted" or "exhausted".
const char* toString(SolveStatus status) noexcept;

/// Search effort and time split of one solve.
struct SolveStats {
  std::uint64_t hl_expanded = 0;   ///< high-level nodes expanded
  std::uint64_t hl_generated = 0;  ///< high-level nodes generated (root included)
  std::uint64_t ll_searches = 0;   ///< low-level searches run
  std::uint64_t ll_expanded = 0;   ///< low-level nodes expanded, all searches
  std::uint64_t ll_generated = 0;  ///< low-level nodes generated, all searches
  double runtime_s = 0.0;          ///< wall time of the solve
  double low_level_s = 0.0;        ///< of which in low-level searches
  double conflicts_s = 0.0;        ///< of which in conflict detection
};

/// A solve's status, solution (when solved) and statistics.
struct SolveResult {
  SolveStatus status = SolveStatus::Infeasible;
  Solution solution;  ///< one path per agent when solved, trailing waits removed
  SolveStats stats;

  /// Whether a solution was found.
  bool solved() const noexcept { return status == SolveStatus::Solved; }
};

}  // namespace mrmp
