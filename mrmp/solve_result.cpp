#include "mrmp/solve_result.hpp"

namespace mrmp {

const char* toString(SolveStatus status) noexcept {
  switch (status) {
    case SolveStatus::Solved:
      return "solved";
    case SolveStatus::Timeout:
      return "timeout";
    case SolveStatus::Infeasible:
      return "infeasible";
    case SolveStatus::NodeLimit:
      return "node_limit";
    case SolveStatus::Interrupted:
      return "interrupted";
    case SolveStatus::Exhausted:
      return "exhausted";
  }
  return "unknown";
}

}  // namespace mrmp
