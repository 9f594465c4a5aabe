#include "mrmp/solvers/pp_solver.hpp"

#include <numeric>
#include <random>

#include "mrmp/solvers/reservation.hpp"
#include "mrmp/solvers/solver_common.hpp"

namespace mrmp {

PpSolver::Params PpSolver::Params::fromList(const ParamList& list) {
  rejectUnknown("pp", list, {"ll_max_expansions", "restarts", "seed", "low_level"});
  Params p;
  for (const auto& [k, v] : list) {
    if (k == "ll_max_expansions") p.low_level.max_expansions = parseUnsigned(k, v);
    if (k == "restarts") p.restarts = parseUnsigned(k, v);
    if (k == "seed") p.seed = parseUnsigned(k, v);
    if (k == "low_level") p.low_level.kind = parseLowLevel(k, v);
  }
  return p;
}

ParamList PpSolver::Params::toList() const {
  return {{"ll_max_expansions", std::to_string(low_level.max_expansions)},
          {"restarts", std::to_string(restarts)},
          {"seed", std::to_string(seed)},
          {"low_level", lowLevelName(low_level.kind)}};
}

SolveResult PpSolver::solve(const SolveInput& input) {
  SolveSession session(input, params_.low_level);
  const Instance& inst = input.instance;
  const auto n = static_cast<AgentId>(inst.size());
  if (!session.goalsReachable(nullptr)) return session.finish(SolveStatus::Infeasible);

  std::vector<AgentId> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 rng(params_.seed);
  ConstraintTable table;
  std::vector<Reservation> reservations;
  Solution solution(n);
  SolveStats& stats = session.stats();
  for (std::uint64_t attempt = 0; attempt <= params_.restarts; ++attempt) {
    if (attempt > 0) {
      // Fisher-Yates with the generator's raw output, identical on every standard library.
      for (AgentId i = n; i > 1; --i) std::swap(order[i - 1], order[rng() % i]);
    }
    ++stats.hl_expanded;
    ++stats.hl_generated;
    bool ok = true;
    for (AgentId i = 0; i < n && ok; ++i) {
      const AgentId a = order[i];
      table.reset(inst.agents[a].goal);
      for (AgentId j = 0; j < i; ++j) {
        reservations.clear();
        reservationsFor(input.conflicts, a, order[j], inst.roadmap(order[j]), solution[order[j]],
                        reservations);
        addReservations(reservations, table);
      }
      LowLevelResult r = session.plan(a, table);
      if (r.status == LowLevelStatus::Stopped)
        return session.finish(statusFor(input.termination.check()));
      ok = r.status == LowLevelStatus::Found;
      if (ok) solution[a] = std::move(r.path);
    }
    if (ok) return session.finish(SolveStatus::Solved, std::move(solution));
    if (const StopReason why = input.termination.check(); why != StopReason::None) {
      return session.finish(statusFor(why));
    }
  }
  // Every order tried failed: PP is incomplete, so a solution may still exist.
  return session.finish(SolveStatus::Exhausted);
}

}  // namespace mrmp
