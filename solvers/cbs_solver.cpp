#include "mrmp/solvers/cbs_solver.hpp"

#include <algorithm>
#include <numeric>
#include <queue>

#include "mrmp/constraint.hpp"
#include "mrmp/solvers/solver_common.hpp"
#include "mrmp/solvers/team_view.hpp"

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

// A constraint-tree node: the constraint added over its parent and the replanned path, with
// the earliest conflict of every pair of agents in conflict (kept until the node is expanded:
// a child's list is its parent's with the replanned agent's pairs recomputed).
struct Node {
  std::uint32_t parent;
  Constraint constraint;  // unused at the root
  std::uint32_t path;     // index into the path pool (agent = constraint.agent)
  long long cost;
  std::vector<Conflict> conflicts;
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
  // The paths of the node being expanded, for the low level's tie-breaking.
  TeamView view(input.conflicts, inst, params_.avoidance_table);
  const bool use_view = params_.avoidance_table && n > 1;
  std::vector<Conflict> found;

  // Root: every agent on its own shortest path, ties broken away from the agents before it.
  for (AgentId a = 0; a < n; ++a) {
    table.reset(inst.agents[a].goal);
    LowLevelResult r = session.plan(a, table, use_view ? view.avoidance(a) : nullptr);
    if (r.status != LowLevelStatus::Found) {
      const StopReason why = input.termination.check();
      if (why != StopReason::None) return session.finish(statusFor(why));
      return session.finish(r.status == LowLevelStatus::ExpansionLimit ? SolveStatus::Exhausted
                                                                       : SolveStatus::Infeasible);
    }
    pool.push_back(std::move(r.path));
    if (use_view) view.set(a, a, pool.back());
  }
  long long root_cost = 0;
  for (const Path& p : pool) root_cost += arrivalTime(p);
  Solution solution(pool.begin(), pool.end());
  std::vector<Conflict> root_conflicts;
  session.timeConflicts([&] {
    for (AgentId a = 0; a < n; ++a) {
      found.clear();
      input.conflicts.conflictsWith(solution, a, solution[a], found);
      for (const Conflict& c : found) {
        if (c.a == a) root_conflicts.push_back(c);  // each pair once
      }
    }
    return 0;
  });
  const auto root_count = std::uint32_t(root_conflicts.size());
  nodes.push_back(Node{kNoParent, Constraint{}, 0, root_cost, std::move(root_conflicts)});
  SolveStats& stats = session.stats();
  stats.hl_generated = 1;

  std::priority_queue<Frontier> open;
  open.push({root_cost, params_.conflict_ties ? root_count : 0, 0});
  std::vector<std::uint32_t> path_of(n), current_of(n);
  std::iota(current_of.begin(), current_of.end(), 0);
  std::vector<char> have(n);
  // Whether a branch was dropped because its low-level search hit the expansion limit: then an
  // empty open list proves nothing.
  bool cut = false;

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
    for (AgentId a = 0; a < n; ++a) {
      if (current_of[a] != path_of[a]) solution[a] = pool[current_of[a] = path_of[a]];
      if (use_view) view.set(a, path_of[a], solution[a]);
    }
    // The earliest conflict of the solution is the earliest of its pairs' earliest conflicts.
    std::vector<Conflict> node_conflicts = std::move(nodes[id].conflicts);
    if (node_conflicts.empty()) return session.finish(SolveStatus::Solved, std::move(solution));
    const Conflict* conflict =
        &*std::min_element(node_conflicts.begin(), node_conflicts.end(), earlier);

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
      if (use_view) view.suspend(a);
      LowLevelResult r = session.plan(a, table, use_view ? view.avoidance(a) : nullptr);
      if (use_view) view.resume(a);
      if (r.status == LowLevelStatus::Stopped) {
        return session.finish(statusFor(input.termination.check()));
      }
      if (r.status == LowLevelStatus::ExpansionLimit) cut = true;
      if (r.status != LowLevelStatus::Found) continue;  // this branch has no solution
      const long long cost = nodes[id].cost - arrivalTime(pool[path_of[a]]) + arrivalTime(r.path);
      // The child's conflicts: the parent's without agent a's pairs, plus a's new ones.
      std::vector<Conflict> child_conflicts;
      session.timeConflicts([&] {
        for (const Conflict& k : node_conflicts) {
          if (k.a != a && k.b != a) child_conflicts.push_back(k);
        }
        input.conflicts.conflictsWith(solution, a, r.path, child_conflicts);
        return 0;
      });
      const auto count = std::uint32_t(child_conflicts.size());
      pool.push_back(std::move(r.path));
      nodes.push_back(
          Node{id, c, std::uint32_t(pool.size() - 1), cost, std::move(child_conflicts)});
      open.push({cost, params_.conflict_ties ? count : 0, std::uint32_t(nodes.size() - 1)});
      ++stats.hl_generated;
    }
  }
  return session.finish(cut ? SolveStatus::Exhausted : SolveStatus::Infeasible);
}

}  // namespace mrmp
