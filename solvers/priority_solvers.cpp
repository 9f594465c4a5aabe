// CBSw/P and PBS: the two explorations of the shared priority search.

#include "mrmp/solvers/cbswp_solver.hpp"
#include "mrmp/solvers/pbs_solver.hpp"
#include "mrmp/solvers/priority_search.hpp"
#include "mrmp/solvers/solver_common.hpp"

namespace mrmp {
namespace {

// Both solvers take the same parameters.
template <class P>
P priorityParams(const std::string& solver, const ParamList& list) {
  rejectUnknown(solver, list, {"ll_max_expansions", "ll_cat", "low_level"});
  P p;
  for (const auto& [k, v] : list) {
    if (k == "ll_max_expansions") p.low_level.max_expansions = parseUnsigned(k, v);
    if (k == "ll_cat") p.avoidance_table = parseBool(k, v);
    if (k == "low_level") p.low_level.kind = parseLowLevel(k, v);
  }
  return p;
}

// "low_level" is listed always where its default is not A* (PBS), otherwise only when set, so
// that CBSw/P keeps the parameter text (and result rows' series keys) it always had.
template <class P>
ParamList priorityList(const P& p) {
  ParamList list{{"ll_max_expansions", std::to_string(p.low_level.max_expansions)},
                 {"ll_cat", p.avoidance_table ? "true" : "false"}};
  if (P{}.low_level.kind != LowLevelKind::AStar || p.low_level.kind != LowLevelKind::AStar) {
    list.emplace_back("low_level", lowLevelName(p.low_level.kind));
  }
  return list;
}

}  // namespace

CbswpSolver::Params CbswpSolver::Params::fromList(const ParamList& list) {
  return priorityParams<Params>("cbswp", list);
}
ParamList CbswpSolver::Params::toList() const { return priorityList(*this); }
SolveResult CbswpSolver::solve(const SolveInput& input) {
  return detail::prioritySearch(input, detail::PriorityOrder::BestFirst, params_.low_level,
                                params_.avoidance_table);
}

PbsSolver::Params PbsSolver::Params::fromList(const ParamList& list) {
  return priorityParams<Params>("pbs", list);
}
ParamList PbsSolver::Params::toList() const { return priorityList(*this); }
SolveResult PbsSolver::solve(const SolveInput& input) {
  return detail::prioritySearch(input, detail::PriorityOrder::DepthFirst, params_.low_level,
                                params_.avoidance_table);
}

}  // namespace mrmp
