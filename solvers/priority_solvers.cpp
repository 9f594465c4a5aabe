// CBSw/P and PBS: the two explorations of the shared priority search.

#include "mrmp/error.hpp"
#include "mrmp/solvers/cbswp_solver.hpp"
#include "mrmp/solvers/pbs_solver.hpp"
#include "mrmp/solvers/priority_search.hpp"
#include "mrmp/solvers/solver_common.hpp"

namespace mrmp {
namespace {

// The parameters both solvers take; PBS has more (`extra`, read by the caller).
template <class P>
P priorityParams(const std::string& solver, const ParamList& list,
                 const std::vector<std::string>& extra = {}) {
  std::vector<std::string> known = {"ll_max_expansions", "ll_cat", "low_level"};
  known.insert(known.end(), extra.begin(), extra.end());
  rejectUnknown(solver, list, known);
  P p;
  for (const auto& [k, v] : list) {
    if (k == "ll_max_expansions") p.low_level.max_expansions = parseUnsigned(k, v);
    if (k == "ll_cat") p.avoidance_table = parseBool(k, v);
    if (k == "low_level") p.low_level.kind = parseLowLevel(k, v);
  }
  return p;
}

PriorityConflict parseConflict(const std::string& key, const std::string& value) {
  if (value == "earliest") return PriorityConflict::Earliest;
  if (value == "newest") return PriorityConflict::Newest;
  throw InputError("parameter '" + key + "': expected earliest or newest, got '" + value + "'");
}

const char* conflictName(PriorityConflict c) {
  return c == PriorityConflict::Newest ? "newest" : "earliest";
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

PrioritySiblings parseSiblings(const std::string& key, const std::string& value) {
  if (value == "eager") return PrioritySiblings::Eager;
  if (value == "lazy") return PrioritySiblings::Lazy;
  if (value == "cost") return PrioritySiblings::Cost;
  throw InputError("parameter '" + key + "': expected eager, lazy or cost, got '" + value + "'");
}

const char* siblingsName(PrioritySiblings s) {
  switch (s) {
    case PrioritySiblings::Lazy:
      return "lazy";
    case PrioritySiblings::Cost:
      return "cost";
    case PrioritySiblings::Eager:
      break;
  }
  return "eager";
}

}  // namespace

CbswpSolver::Params CbswpSolver::Params::fromList(const ParamList& list) {
  return priorityParams<Params>("cbswp", list);
}
ParamList CbswpSolver::Params::toList() const { return priorityList(*this); }
SolveResult CbswpSolver::solve(const SolveInput& input) {
  detail::PriorityOptions options;
  options.order = detail::PriorityOrder::BestFirst;
  options.low_level = params_.low_level;
  options.avoidance_table = params_.avoidance_table;
  return detail::prioritySearch(input, options);
}

PbsSolver::Params PbsSolver::Params::fromList(const ParamList& list) {
  Params p = priorityParams<Params>("pbs", list, {"conflict", "siblings", "restart"});
  for (const auto& [k, v] : list) {
    if (k == "conflict") p.conflict = parseConflict(k, v);
    if (k == "siblings") p.siblings = parseSiblings(k, v);
    if (k == "restart") {
      const auto r = parseUnsigned(k, v);
      if (r > 1000000) {
        throw InputError("parameter 'restart': expected 0 to 1000000, got '" + v + "'");
      }
      p.restart_per_agent = std::uint32_t(r);
    }
  }
  return p;
}
ParamList PbsSolver::Params::toList() const {
  ParamList list = priorityList(*this);
  list.emplace_back("conflict", conflictName(conflict));
  list.emplace_back("siblings", siblingsName(siblings));
  list.emplace_back("restart", std::to_string(restart_per_agent));
  return list;
}
SolveResult PbsSolver::solve(const SolveInput& input) {
  detail::PriorityOptions options;
  options.order = detail::PriorityOrder::DepthFirst;
  options.low_level = params_.low_level;
  options.avoidance_table = params_.avoidance_table;
  options.conflict = params_.conflict;
  options.siblings = params_.siblings;
  options.restart_per_agent = params_.restart_per_agent;
  return detail::prioritySearch(input, options);
}

}  // namespace mrmp
