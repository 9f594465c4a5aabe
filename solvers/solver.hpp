#pragma once
/// \file
/// The interface every multi-agent solver implements.

#include <memory>
#include <string>

#include "mrmp/conflict_checker.hpp"
#include "mrmp/instance.hpp"
#include "mrmp/params.hpp"
#include "mrmp/solve_result.hpp"
#include "mrmp/termination.hpp"
#include "mrmp/solvers/distance_table.hpp"

namespace mrmp {

/// What a solve works on. The conflict checker must have been built for `instance`.
struct SolveInput {
  const Instance& instance;
  const ConflictChecker& conflicts;
  const Termination& termination;
  /// Shared heuristic tables; when null the solver computes its own.
  DistanceCache* distances = nullptr;
};

/// A multi-agent path-finding solver. Solvers see roadmaps and conflicts only through the core
/// interfaces. A solver object may be reused for several solves, one at a time.
class Solver {
 public:
  virtual ~Solver() = default;
  /// The registry name ("cbs", "cbswp", ...).
  virtual std::string name() const = 0;
  /// The parameters in effect, as key/value pairs (what a result row records).
  virtual ParamList params() const = 0;
  /// Solves `input`. Never throws for a hard instance: failures are statuses. `infeasible`
  /// means proven unsolvable (e.g. a goal unreachable from its start); a search that ends
  /// without a solution and without such a proof (an incomplete solver's) is `exhausted`. Throws
  /// InputError only for an inconsistent input (e.g. a checker for another instance).
  virtual SolveResult solve(const SolveInput& input) = 0;
};

}  // namespace mrmp
