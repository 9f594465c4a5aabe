#include "mrmp/solvers/solver_registry.hpp"

#include "mrmp/error.hpp"
#include "mrmp/solvers/cbs_solver.hpp"
#include "mrmp/solvers/cbswp_solver.hpp"
#include "mrmp/solvers/pbs_solver.hpp"
#include "mrmp/solvers/pp_solver.hpp"

namespace mrmp {
namespace {

struct Entry {
  const char* name;
  const char* description;
  std::unique_ptr<Solver> (*make)(const ParamList&);
};

template <class S>
std::unique_ptr<Solver> make(const ParamList& params) {
  return std::make_unique<S>(S::Params::fromList(params));
}

std::unique_ptr<Solver> makeCbsh(const ParamList& params) {
  return std::make_unique<CbsSolver>(
      CbsSolver::Params::fromList(params, CbsSolver::Params::cbsh(), "cbsh"), "cbsh");
}

// One line per solver: adding a solver is a new file and a line here.
const Entry kSolvers[] = {
    {"cbs", "Conflict-Based Search, motion constraints (optimal)", &make<CbsSolver>},
    {"cbsh",
     "CBS with conflict prioritisation, bypass, the WDG heuristic and target reasoning (optimal)",
     &makeCbsh},
    {"cbswp", "CBS with priorities: best-first priority search (aggressive constraints)",
     &make<CbswpSolver>},
    {"pbs", "Priority-Based Search: depth-first priority search", &make<PbsSolver>},
    {"pp", "Prioritized planning, optional random restarts", &make<PpSolver>},
};

}  // namespace

std::vector<std::string> solverNames() {
  std::vector<std::string> out;
  for (const Entry& e : kSolvers) out.emplace_back(e.name);
  return out;
}

std::string solverDescription(const std::string& name) {
  for (const Entry& e : kSolvers) {
    if (name == e.name) return e.description;
  }
  return {};
}

std::unique_ptr<Solver> makeSolver(const std::string& name, const ParamList& params) {
  for (const Entry& e : kSolvers) {
    if (name == e.name) return e.make(params);
  }
  std::string known;
  for (const Entry& e : kSolvers) known += (known.empty() ? "" : ", ") + std::string(e.name);
  throw InputError("unknown solver '" + name + "' (known: " + known + ")");
}

}  // namespace mrmp
