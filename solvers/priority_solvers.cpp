// CBSw/P and PBS: the two explorations of the shared priority search.

#include "solvers/cbswp_solver.hpp"
#include "solvers/pbs_solver.hpp"
#include "solvers/priority_search.hpp"
#include "solvers/solver_common.hpp"

namespace mrmp {
namespace {

LowLevelParams lowLevelFromList(const std::string& solver, const ParamList& list) {
  rejectUnknown(solver, list, {"ll_max_expansions"});
  LowLevelParams p;
  for (const auto& [k, v] : list) {
    if (k == "ll_max_expansions") p.max_expansions = parseUnsigned(k, v);
  }
  return p;
}

ParamList lowLevelToList(const LowLevelParams& p) {
  return {{"ll_max_expansions", std::to_string(p.max_expansions)}};
}

}  // namespace

CbswpSolver::Params CbswpSolver::Params::fromList(const ParamList& list) {
  return Params{lowLevelFromList("cbswp", list)};
}
ParamList CbswpSolver::Params::toList() const { return lowLevelToList(low_level); }
SolveResult CbswpSolver::solve(const SolveInput& input) {
  return detail::prioritySearch(input, detail::PriorityOrder::BestFirst, params_.low_level);
}

PbsSolver::Params PbsSolver::Params::fromList(const ParamList& list) {
  return Params{lowLevelFromList("pbs", list)};
}
ParamList PbsSolver::Params::toList() const { return lowLevelToList(low_level); }
SolveResult PbsSolver::solve(const SolveInput& input) {
  return detail::prioritySearch(input, detail::PriorityOrder::DepthFirst, params_.low_level);
}

}  // namespace mrmp
