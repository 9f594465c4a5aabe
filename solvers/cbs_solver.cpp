#include "solvers/cbs_solver.hpp"

#include <queue>

#include "mrmp/constraint.hpp"
#include "solvers/solver_common.hpp"

namespace mrmp {

CbsSolver::Params CbsSolver::Params::fromList(const ParamList& list) {
  rejectUnknown("cbs", list, {"ll_max_expansions", "hl_conflict_ties", "ll_cat"});
  Params p;
  for (const auto& [k, v] : list) {
    if (k == "ll_max_expansions") p.low_level.max_expansions = parseUnsigned(k, v);
    if (k == "hl_conflict_ties") p.conflict_ties = parseBool(k, v);
    if (k == "ll_cat") p.avoidance_table = parseBool(k, v);
  }
  return p;
}

ParamList CbsSolver::Params::toList() const {
  return {{"ll_max_expansions", std::to_string(low_level.max_expansions)},
          {"hl_conflict_ties", conflict_ties ? "true" : "false"},
          {"ll_cat", avoidance_table ? "true" : "false"}};
}

namespace {

constexpr std::uint32_t kNoParent = std::uint32_t(-1);

// A constraint-tree node: the constraint added over its parent and the replanned path.
struct Node {
  std::uint32_t parent;
  Constraint constraint;  // unused at the root
  std::uint32_t path;     // index into the path pool (agent = constraint.agent)
  long long cost;
  std::uint32_t conflicts;  // pairs of agents in conflict
};

struct Frontier {
  long long cost;
  std::uint32_t conflicts;
  std::uint32_t node;
  bool operator<(const Frontier& o) const {  // priority_queue: largest first
    if (cost != o.cost) return cost > o.cost;
    if (conflicts != o.conflicts) return conflicts > o.conflicts;
    return node < o.node;
  }
};

}  // namespace

SolveResult CbsSolver::solve(const SolveInput& input) {
  SolveSession session(input, params_.low_level);
  const Instance& inst = input.instance;
  const auto n = static_cast<AgentId>(inst.size());
  if (!session.goalsReachable(nullptr)) return session.finish(SolveStatus::Infeasible);

  std::vector<Node> nodes;
  std::vector<Path> pool;  // pool[0..n) are the root paths
  ConstraintTable table;
  ConflictAvoidanceTable cat;
  std::vector<Conflict> found;

  // Root: every agent on its own shortest path.
  for (AgentId a = 0; a < n; ++a) {
    table.reset(inst.agents[a].goal);
    LowLevelResult r = session.plan(a, table);
    if (r.status != LowLevelStatus::Found) {
      const StopReason why = input.termination.check();
      return session.finish(why != StopReason::None ? statusFor(why) : SolveStatus::Infeasible);
    }
    pool.push_back(std::move(r.path));
  }
  long long root_cost = 0;
  for (const Path& p : pool) root_cost += arrivalTime(p);
  std::uint32_t root_conflicts = 0;
  for (AgentId a = 0; a < n && params_.conflict_ties; ++a) {
    for (AgentId b = a + 1; b < n; ++b) {
      root_conflicts += input.conflicts.pathsConflict(a, pool[a], b, pool[b]) ? 1 : 0;
    }
  }
  nodes.push_back(Node{kNoParent, Constraint{}, 0, root_cost, root_conflicts});
  SolveStats& stats = session.stats();
  stats.hl_generated = 1;

  std::priority_queue<Frontier> open;
  open.push({root_cost, root_conflicts, 0});
  Solution solution(n);
  std::vector<std::uint32_t> path_of(n);
  std::vector<char> have(n);

  // The paths of node i: for each agent, the deepest replanned path on the way to the root.
  auto collect = [&](std::uint32_t i) {
    std::fill(have.begin(), have.end(), 0);
    AgentId missing = n;
    for (; i != 0 && missing > 0; i = nodes[i].parent) {
      const AgentId a = nodes[i].constraint.agent;
      if (!have[a]) {
        have[a] = 1;
        path_of[a] = nodes[i].path;
        --missing;
      }
    }
    for (AgentId a = 0; a < n; ++a) {
      if (!have[a]) path_of[a] = a;
    }
  };

  while (!open.empty()) {
    if (const StopReason why = input.termination.check(stats.hl_expanded);
        why != StopReason::None) {
      return session.finish(statusFor(why));
    }
    const std::uint32_t id = open.top().node;
    open.pop();
    ++stats.hl_expanded;
    collect(id);
    for (AgentId a = 0; a < n; ++a) solution[a] = pool[path_of[a]];
    const std::optional<Conflict> conflict =
        session.timeConflicts([&] { return input.conflicts.firstConflict(solution); });
    if (!conflict) return session.finish(SolveStatus::Solved, std::move(solution));

    const bool motion = conflict->kind == ConflictKind::Motion;
    const Constraint branches[2] = {
        constraintFor(conflict->a, conflict->place_a, motion, conflict->t,
                      inst.roadmap(conflict->a)),
        constraintFor(conflict->b, conflict->place_b, motion, conflict->t,
                      inst.roadmap(conflict->b)),
    };
    for (const Constraint& c : branches) {
      const AgentId a = c.agent;
      table.reset(inst.agents[a].goal);
      table.add(c, inst.roadmap(a));
      for (std::uint32_t i = id; i != 0; i = nodes[i].parent) {
        if (nodes[i].constraint.agent == a) table.add(nodes[i].constraint, inst.roadmap(a));
      }
      cat.clear();
      for (AgentId b = 0; b < n && params_.avoidance_table; ++b) {
        if (b != a) cat.addPath(inst.roadmap(b), solution[b]);
      }
      LowLevelResult r = session.plan(a, table, params_.avoidance_table ? &cat : nullptr);
      if (r.status == LowLevelStatus::Stopped) {
        return session.finish(statusFor(input.termination.check()));
      }
      if (r.status != LowLevelStatus::Found) continue;  // this branch has no solution
      const long long cost = nodes[id].cost - arrivalTime(pool[path_of[a]]) + arrivalTime(r.path);
      // Conflicting pairs of the child: the parent's, with agent a's pairs recounted.
      const std::uint32_t conflicts = !params_.conflict_ties ? 0 : session.timeConflicts([&] {
        found.clear();
        input.conflicts.conflictsWith(solution, a, solution[a], found);
        std::uint32_t k = nodes[id].conflicts - std::uint32_t(found.size());
        found.clear();
        input.conflicts.conflictsWith(solution, a, r.path, found);
        return k + std::uint32_t(found.size());
      });
      pool.push_back(std::move(r.path));
      nodes.push_back(Node{id, c, std::uint32_t(pool.size() - 1), cost, conflicts});
      open.push({cost, conflicts, std::uint32_t(nodes.size() - 1)});
      ++stats.hl_generated;
    }
  }
  return session.finish(SolveStatus::Infeasible);
}

}  // namespace mrmp
