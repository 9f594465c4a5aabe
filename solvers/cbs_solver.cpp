#include "mrmp/solvers/cbs_solver.hpp"

#include <algorithm>
#include <map>
#include <memory>
#include <numeric>
#include <optional>
#include <queue>

#include "mrmp/constraint.hpp"
#include "mrmp/error.hpp"
#include "mrmp/solvers/cbs_heuristic.hpp"
#include "mrmp/solvers/corridor_reasoning.hpp"
#include "mrmp/solvers/rectangle_reasoning.hpp"
#include "mrmp/solvers/reservation.hpp"
#include "mrmp/solvers/solver_common.hpp"
#include "mrmp/solvers/team_view.hpp"

namespace mrmp {

CbsSolver::Params CbsSolver::Params::fromList(const ParamList& list) {
  return fromList(list, Params{}, "cbs");
}

CbsSolver::Params CbsSolver::Params::fromList(const ParamList& list, const Params& defaults,
                                              const std::string& solver) {
  rejectUnknown(solver, list,
                {"ll_max_expansions", "hl_conflict_ties", "ll_cat", "prioritize_conflicts",
                 "bypass", "heuristic", "low_level", "target_reasoning", "corridor_reasoning",
                 "disjoint_splitting", "rectangle_reasoning", "wdg_nodes"});
  Params p = defaults;
  for (const auto& [k, v] : list) {
    if (k == "ll_max_expansions") p.low_level.max_expansions = parseUnsigned(k, v);
    if (k == "hl_conflict_ties") p.conflict_ties = parseBool(k, v);
    if (k == "ll_cat") p.avoidance_table = parseBool(k, v);
    if (k == "prioritize_conflicts") p.prioritize_conflicts = parseBool(k, v);
    if (k == "bypass") p.bypass = parseBool(k, v);
    if (k == "target_reasoning") p.target_reasoning = parseBool(k, v);
    if (k == "corridor_reasoning") p.corridor_reasoning = parseBool(k, v);
    if (k == "disjoint_splitting") p.disjoint_splitting = parseBool(k, v);
    if (k == "rectangle_reasoning") p.rectangle_reasoning = parseBool(k, v);
    if (k == "wdg_nodes") {
      p.wdg_nodes = parseUnsigned(k, v);
      if (p.wdg_nodes == 0) throw InputError("parameter 'wdg_nodes': expected 1 or more, got 0");
    }
    if (k == "heuristic") p.heuristic = parseCbsHeuristic(k, v);
    if (k == "low_level") p.low_level.kind = parseLowLevel(k, v);
  }
  return p;
}

CbsSolver::Params CbsSolver::Params::cbsh() {
  Params p;
  p.prioritize_conflicts = true;
  p.bypass = true;
  p.heuristic = CbsHeuristic::Wdg;
  p.target_reasoning = true;
  p.corridor_reasoning = true;
  p.disjoint_splitting = true;
  p.rectangle_reasoning = true;
  return p;
}

ParamList CbsSolver::Params::toList() const {
  ParamList list{{"ll_max_expansions", std::to_string(low_level.max_expansions)},
                 {"hl_conflict_ties", conflict_ties ? "true" : "false"},
                 {"ll_cat", avoidance_table ? "true" : "false"}};
  // The improvements only when on: vanilla CBS keeps the parameter text (and the result rows'
  // series keys) it always had.
  if (prioritize_conflicts) list.emplace_back("prioritize_conflicts", "true");
  if (bypass) list.emplace_back("bypass", "true");
  if (heuristic != CbsHeuristic::None) list.emplace_back("heuristic", toString(heuristic));
  if (heuristic == CbsHeuristic::Wdg) list.emplace_back("wdg_nodes", std::to_string(wdg_nodes));
  if (target_reasoning) list.emplace_back("target_reasoning", "true");
  if (corridor_reasoning) list.emplace_back("corridor_reasoning", "true");
  if (disjoint_splitting) list.emplace_back("disjoint_splitting", "true");
  if (rectangle_reasoning) list.emplace_back("rectangle_reasoning", "true");
  if (low_level.kind != LowLevelKind::AStar) {
    list.emplace_back("low_level", lowLevelName(low_level.kind));
  }
  return list;
}

namespace {

constexpr std::uint32_t kNoParent = std::uint32_t(-1);

// A constraint-tree node: the constraint added over its parent and the replanned path, with
// the earliest conflict of every pair of agents in conflict (kept until the node is expanded:
// a child's list is its parent's with the replanned agent's pairs recomputed). `adopted` holds
// the paths a bypass gave the node (agent, pool index), later ones overriding earlier ones.
struct Node {
  std::uint32_t parent;
  Constraint constraint;  // unused at the root
  std::uint32_t path;     // index into the path pool (agent = constraint.agent)
  long long cost;
  long long f;  // cost + h as far as known
  std::vector<Conflict> conflicts;
  std::vector<std::pair<AgentId, std::uint32_t>> adopted;
  bool h_known = false;
};

struct Frontier {
  long long f;
  std::uint32_t conflicts;
  std::uint32_t node;
  bool operator<(const Frontier& o) const {  // priority_queue: largest first
    if (f != o.f) return f > o.f;
    if (conflicts != o.conflicts) return conflicts > o.conflicts;
    return node < o.node;
  }
};

// A child made while expanding a node, added once the expansion has not bypassed.
struct Child {
  Constraint constraint;
  std::uint32_t path;
  long long cost;
  std::vector<Conflict> conflicts;
  std::vector<std::pair<AgentId, std::uint32_t>> adopted;  // a positive child's replanned agents
};

// Whether `path` of an agent on `roadmap` does something `reservations` forbid.
bool violates(const Roadmap& roadmap, const Path& path,
              const std::vector<Reservation>& reservations) {
  for (const Reservation& r : reservations) {
    if (r.t < 0) continue;
    PathCursor cursor(roadmap, path);
    if (r.kind == Reservation::Kind::Vertex) {
      const Place p = cursor.stateAt(r.t);
      if (p.atVertex() && p.vertex == r.id) return true;
    } else {
      const Place m = cursor.motionAt(r.t);
      if (r.kind == Reservation::Kind::Wait ? m.atVertex() && m.vertex == r.id
                                            : !m.atVertex() && m.edge == r.id && m.step == 0) {
        return true;
      }
    }
  }
  return false;
}

// The positive constraint of disjoint splitting that keeps `agent` at `place` (a state at t, or
// a motion over [t, t+1]): at a vertex, waiting there, or on an edge of one timestep; nothing
// (kind Vertex) for a place inside a longer edge.
std::optional<Constraint> positiveFor(AgentId agent, const Place& place, bool motion, Timestep t,
                                      const Roadmap& roadmap) {
  if (place.atVertex()) {
    return Constraint{agent, ConstraintKind::Positive, place.vertex,
                      motion ? place.vertex : kNoVertex, t};
  }
  if (motion && place.step == 0 && roadmap.duration(place.edge) == 1) {
    return Constraint{agent, ConstraintKind::Positive, roadmap.source(place.edge),
                      roadmap.target(place.edge), t};
  }
  return std::nullopt;
}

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

  // Target reasoning's "avoid agent b resting at its goal from t on" for agent a: the
  // reservations of b resting there from time 0, per pair of agents, shifted to t.
  std::map<std::pair<AgentId, AgentId>, std::vector<Reservation>> resting;
  auto addConstraint = [&](const Constraint& c, ConstraintTable& t) {
    if (c.kind != ConstraintKind::AvoidResting) {
      t.add(c, inst.roadmap(c.agent));
      return;
    }
    auto [it, added] = resting.try_emplace({c.agent, c.other});
    if (added) restingReservations(input.conflicts, c.agent, c.other, c.from, 0, it->second);
    addReservations(it->second, t, c.t);
  };
  // Disjoint splitting: what a positive constraint of agent c.agent asks of agent a.
  std::vector<Reservation> implied;
  auto impliedBy = [&](const Constraint& c, AgentId a, std::vector<Reservation>& out) {
    const Roadmap& r = inst.roadmap(c.agent);
    if (c.to == kNoVertex) {
      momentReservations(input.conflicts, a, c.agent, vertexPlace(c.from), c.t, nullptr, out);
      return;
    }
    const Place motion =
        c.to == c.from ? vertexPlace(c.from) : Place{c.from, r.findEdge(c.from, c.to), 0};
    momentReservations(input.conflicts, a, c.agent, vertexPlace(c.from), c.t, &motion, out);
    momentReservations(input.conflicts, a, c.agent, vertexPlace(c.to), c.t + 1, nullptr, out);
  };
  // A constraint of node on agent a's table: its own, or what another agent's positive
  // constraint asks of it.
  auto addFor = [&](AgentId a, const Constraint& c, ConstraintTable& t) {
    if (c.agent == a) {
      addConstraint(c, t);
    } else if (c.kind == ConstraintKind::Positive) {
      implied.clear();
      impliedBy(c, a, implied);
      addReservations(implied, t);
    }
  };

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
  nodes.push_back(
      Node{kNoParent, Constraint{}, 0, root_cost, root_cost, std::move(root_conflicts), {}});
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

  // Agent a's constraints at node i: those of the nodes on the way to the root.
  // (Without length constraints when not `lengths`: corridor reasoning's travel times concern
  // other vertices than the agent's goal.)
  auto addConstraintsOf = [&](AgentId a, std::uint32_t i, ConstraintTable& t, bool lengths) {
    for (; i != 0; i = nodes[i].parent) {
      if (lengths || nodes[i].constraint.kind != ConstraintKind::Length) {
        addFor(a, nodes[i].constraint, t);
      }
    }
  };
  auto addConstraints = [&](AgentId a, std::uint32_t i, ConstraintTable& t) {
    addConstraintsOf(a, i, t, true);
  };
  // The paths of node i: for each agent, the latest path given to it on the way to the root
  // (a bypass's adopted path is later than the node's own).
  auto collect = [&](std::uint32_t i) {
    std::fill(have.begin(), have.end(), 0);
    AgentId missing = n;
    auto take = [&](AgentId a, std::uint32_t path) {
      if (!have[a]) {
        have[a] = 1;
        path_of[a] = path;
        --missing;
      }
    };
    for (; missing > 0; i = nodes[i].parent) {
      const auto& adopted = nodes[i].adopted;
      for (auto it = adopted.rbegin(); it != adopted.rend(); ++it) take(it->first, it->second);
      if (i == 0) break;
      take(nodes[i].constraint.agent, nodes[i].path);
    }
    for (AgentId a = 0; a < n; ++a) {
      if (!have[a]) path_of[a] = a;
    }
  };

  // Conflict classification and the heuristic, from MDDs.
  const bool reasoning = params_.prioritize_conflicts || params_.heuristic != CbsHeuristic::None;
  std::unique_ptr<detail::CbsReasoner> reasoner;
  if (reasoning) {
    reasoner = std::make_unique<detail::CbsReasoner>(
        inst, input.conflicts,
        [&](AgentId a) -> const DistanceTable& { return session.distances(a); }, addConstraints,
        [&](AgentId a, const ConstraintTable& t) { return session.plan(a, t); });
    reasoner->setPairNodeBudget(params_.wdg_nodes);
  }
  std::vector<std::uint32_t> cnode_of(n);  // each agent's constraint node (cbs_heuristic.hpp)
  std::vector<detail::Cardinality> classes;
  auto findConstraintNodes = [&](std::uint32_t i) {
    std::fill(have.begin(), have.end(), 0);
    std::fill(cnode_of.begin(), cnode_of.end(), 0);
    for (AgentId missing = n; i != 0 && missing > 0; i = nodes[i].parent) {
      const AgentId a = nodes[i].constraint.agent;
      if (!have[a]) {
        have[a] = 1;
        cnode_of[a] = i;
        --missing;
      }
    }
  };
  // Rectangle reasoning: with MDDs, each conflict's best rectangle, found while classifying it
  // (a cardinal rectangle makes its conflict cardinal).
  std::unique_ptr<detail::RectangleReasoner> rectangles;
  if (params_.rectangle_reasoning) {
    rectangles = std::make_unique<detail::RectangleReasoner>(inst, input.conflicts);
  }
  std::vector<std::optional<detail::RectangleReasoner::Rectangle>> rectangle_of;
  auto classify = [&](const std::vector<Conflict>& conflicts) {
    session.timeConflicts([&] {
      classes.clear();
      rectangle_of.clear();
      for (const Conflict& c : conflicts) {
        const Mdd& ma = reasoner->mdd(c.a, cnode_of[c.a], arrivalTime(solution[c.a]));
        const Mdd& mb = reasoner->mdd(c.b, cnode_of[c.b], arrivalTime(solution[c.b]));
        classes.push_back(detail::CbsReasoner::classify(c, ma, mb));
        if (!rectangles) continue;
        rectangle_of.emplace_back();
        if (classes.back() == detail::Cardinality::Cardinal) continue;
        rectangle_of.back() = rectangles->find(c, solution, &ma, &mb);
        if (!rectangle_of.back()) continue;
        const int cardinal = rectangle_of.back()->cardinal;
        if (cardinal == 2) classes.back() = detail::Cardinality::Cardinal;
        if (cardinal == 1) classes.back() = detail::Cardinality::SemiCardinal;
      }
      return 0;
    });
  };
  std::unique_ptr<detail::CorridorReasoner> corridors;
  if (params_.corridor_reasoning) {
    corridors = std::make_unique<detail::CorridorReasoner>(inst, input.conflicts);
  }

  // Whether a conflict is a target conflict (target reasoning): an agent rests at its goal then.
  auto isTarget = [&](const Conflict& c) {
    return arrivalTime(solution[c.a]) <= c.t || arrivalTime(solution[c.b]) <= c.t;
  };
  // The conflict to split on: the first in time, or with prioritize_conflicts the first of the
  // most cardinal ones (with target_reasoning, target conflicts before the others among them).
  auto choose = [&](const std::vector<Conflict>& conflicts) {
    if (!params_.prioritize_conflicts) {
      return &*std::min_element(conflicts.begin(), conflicts.end(), earlier);
    }
    // Among equally cardinal conflicts: target conflicts, then corridor conflicts, then
    // rectangles, then time.
    auto kind = [&](const Conflict& c) {
      if (params_.target_reasoning && isTarget(c)) return 0;
      if (corridors && corridors->inCorridor(c)) return 1;
      if (!rectangle_of.empty() && rectangle_of[std::size_t(&c - conflicts.data())]) return 2;
      return 3;
    };
    std::size_t best = 0;
    int best_kind = kind(conflicts[0]);
    for (std::size_t i = 1; i < conflicts.size(); ++i) {
      if (classes[i] > classes[best]) continue;
      const int k = kind(conflicts[i]);
      if (classes[i] < classes[best] || k < best_kind ||
          (k == best_kind && earlier(conflicts[i], conflicts[best]))) {
        best = i;
        best_kind = k;
      }
    }
    return &conflicts[best];
  };

  // Plans agent o against `table` (filled by the caller), ties broken away from the node's other
  // paths; notes a search cut by the expansion limit.
  auto replan = [&](AgentId o) {
    if (use_view) view.suspend(o);
    LowLevelResult r = session.plan(o, table, use_view ? view.avoidance(o) : nullptr);
    if (use_view) view.resume(o);
    if (r.status == LowLevelStatus::ExpansionLimit) cut = true;
    return r;
  };

  std::vector<Child> children;
  while (!open.empty()) {
    if (const StopReason why = input.termination.check(stats.hl_expanded);
        why != StopReason::None) {
      return session.finish(statusFor(why));
    }
    const Frontier top = open.top();
    const std::uint32_t id = top.node;
    open.pop();
    collect(id);
    for (AgentId a = 0; a < n; ++a) {
      if (current_of[a] != path_of[a]) solution[a] = pool[current_of[a] = path_of[a]];
      if (use_view) view.set(a, path_of[a], solution[a]);
    }
    if (reasoning && !nodes[id].conflicts.empty()) {
      reasoner->startNode();
      findConstraintNodes(id);
      classify(nodes[id].conflicts);
      if (!nodes[id].h_known && params_.heuristic != CbsHeuristic::None) {
        nodes[id].h_known = true;
        const long long h = session.timeConflicts([&] {
          return reasoner->heuristic(
              params_.heuristic, nodes[id].conflicts, classes,
              [&](AgentId a) { return cnode_of[a]; },
              [&](AgentId a) { return arrivalTime(solution[a]); });
        });
        nodes[id].f = std::max(nodes[id].f, nodes[id].cost + h);
        if (nodes[id].f > top.f) {  // no longer the best node: back to the open list
          open.push({nodes[id].f, top.conflicts, id});
          continue;
        }
      }
    }
    ++stats.hl_expanded;
    // The earliest conflict of the solution is the earliest of its pairs' earliest conflicts.
    std::vector<Conflict> node_conflicts = std::move(nodes[id].conflicts);
    if (node_conflicts.empty()) return session.finish(SolveStatus::Solved, std::move(solution));

    // Split on a conflict; after a bypass, split the improved node again.
    for (bool bypassed = true; bypassed;) {
      bypassed = false;
      children.clear();
      const Conflict* conflict = choose(node_conflicts);
      const bool motion = conflict->kind == ConflictKind::Motion;
      Constraint branches[2] = {
          constraintFor(conflict->a, conflict->place_a, motion, conflict->t,
                        inst.roadmap(conflict->a)),
          constraintFor(conflict->b, conflict->place_b, motion, conflict->t,
                        inst.roadmap(conflict->b)),
      };
      // A target, corridor or rectangle split, which disjoint splitting leaves.
      bool special_split = false;
      if (params_.target_reasoning) {
        // A target conflict: one agent (the later to arrive when both are) rests at its goal.
        // Either its arrival is later than t, or it rests there at every time from t on, and
        // then the other agent must keep off every place conflicting with it from t on.
        const Timestep arrive[2] = {arrivalTime(solution[conflict->a]),
                                    arrivalTime(solution[conflict->b])};
        const bool rests[2] = {arrive[0] <= conflict->t, arrive[1] <= conflict->t};
        if (rests[0] || rests[1]) {
          const int r = rests[0] && (!rests[1] || arrive[0] > arrive[1]) ? 0 : 1;
          const AgentId resting_agent = branches[r].agent, other = branches[1 - r].agent;
          const VertexId goal = inst.agents[resting_agent].goal;
          branches[r] = Constraint{resting_agent, ConstraintKind::Length, goal, goal, conflict->t};
          branches[1 - r] = Constraint{
              other, ConstraintKind::AvoidResting, goal, kNoVertex, conflict->t, resting_agent};
          special_split = true;
        }
      }
      if (corridors && !special_split) {
        // Two agents crossing a corridor in opposite directions: one of them reaches its far
        // end late (corridor_reasoning.hpp).
        const auto ranges = session.timeConflicts([&] {
          return corridors->branches(
              *conflict, solution,
              [&](AgentId a, ConstraintTable& t) { addConstraintsOf(a, id, t, false); },
              input.termination);
        });
        if (ranges) {
          branches[0] = (*ranges)[0];
          branches[1] = (*ranges)[1];
          special_split = true;
        }
      }
      if (rectangles && !special_split) {
        // Two agents crossing a rectangle on Manhattan paths: one of them keeps off its far
        // side at the earliest times (rectangle_reasoning.hpp).
        const auto index = std::size_t(conflict - node_conflicts.data());
        const auto rectangle = session.timeConflicts([&] {
          return reasoning ? rectangle_of[index]
                           : rectangles->find(*conflict, solution, nullptr, nullptr);
        });
        if (rectangle) {
          branches[0] = rectangle->branches[0];
          branches[1] = rectangle->branches[1];
          special_split = true;
        }
      }
      if (params_.disjoint_splitting && !special_split) {
        // Disjoint splitting: one agent at its place then, or not. The other agents keep off
        // every place conflicting with it in the first branch, so the branches share no solution.
        for (int i = 0; i < 2; ++i) {
          const AgentId x = i == 0 ? conflict->a : conflict->b;
          const Place& place = i == 0 ? conflict->place_a : conflict->place_b;
          if (auto positive = positiveFor(x, place, motion, conflict->t, inst.roadmap(x))) {
            branches[0] = *positive;
            branches[1] = constraintFor(x, place, motion, conflict->t, inst.roadmap(x));
            break;
          }
        }
      }
      for (const Constraint& c : branches) {
        const AgentId a = c.agent;
        if (c.kind == ConstraintKind::Positive) {
          // The agent keeps its path; every other agent whose path conflicts with it there is
          // replanned. No bypass from this child.
          Child child{c, path_of[a], nodes[id].cost, {}, {}};
          bool feasible = true;
          for (AgentId o = 0; o < n && feasible; ++o) {
            if (o == a) continue;
            implied.clear();
            impliedBy(c, o, implied);
            if (!violates(inst.roadmap(o), solution[o], implied)) continue;
            table.reset(inst.agents[o].goal);
            addReservations(implied, table);
            addConstraints(o, id, table);
            LowLevelResult r = replan(o);
            if (r.status == LowLevelStatus::Stopped) {
              return session.finish(statusFor(input.termination.check()));
            }
            feasible = r.status == LowLevelStatus::Found;
            if (!feasible) break;
            child.cost += arrivalTime(r.path) - arrivalTime(solution[o]);
            pool.push_back(std::move(r.path));
            child.adopted.emplace_back(o, std::uint32_t(pool.size() - 1));
          }
          if (!feasible) continue;  // this branch has no solution
          // The child's conflicts: the parent's without the replanned agents' pairs, plus theirs
          // (each pair once), with every replanned path in place.
          session.timeConflicts([&] {
            auto moved = [&](AgentId x) {
              for (const auto& [o, path] : child.adopted) {
                if (o == x) return true;
              }
              return false;
            };
            for (const Conflict& k : node_conflicts) {
              if (!moved(k.a) && !moved(k.b)) child.conflicts.push_back(k);
            }
            for (const auto& [o, path] : child.adopted) std::swap(solution[o], pool[path]);
            for (std::size_t j = 0; j < child.adopted.size(); ++j) {
              const AgentId o = child.adopted[j].first;
              found.clear();
              input.conflicts.conflictsWith(solution, o, solution[o], found);
              for (const Conflict& k : found) {
                const AgentId other = k.a == o ? k.b : k.a;
                bool earlier_moved = false;
                for (std::size_t q = 0; q < j; ++q)
                  earlier_moved |= child.adopted[q].first == other;
                if (!earlier_moved) child.conflicts.push_back(k);
              }
            }
            for (const auto& [o, path] : child.adopted) std::swap(solution[o], pool[path]);
            return 0;
          });
          children.push_back(std::move(child));
          continue;
        }
        table.reset(inst.agents[a].goal);
        addConstraint(c, table);
        addConstraints(a, id, table);
        LowLevelResult r = replan(a);
        if (r.status == LowLevelStatus::Stopped) {
          return session.finish(statusFor(input.termination.check()));
        }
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
        pool.push_back(std::move(r.path));
        const auto path = std::uint32_t(pool.size() - 1);
        if (params_.bypass && cost == nodes[id].cost &&
            child_conflicts.size() < node_conflicts.size()) {
          // Same cost, fewer conflicts, and a path the node's own constraints allow: adopt it.
          nodes[id].adopted.emplace_back(a, path);
          path_of[a] = current_of[a] = path;
          solution[a] = pool[path];
          if (use_view) view.set(a, path, solution[a]);
          node_conflicts = std::move(child_conflicts);
          bypassed = true;
          break;
        }
        children.push_back(Child{c, path, cost, std::move(child_conflicts), {}});
      }
      if (!bypassed) break;
      if (node_conflicts.empty()) return session.finish(SolveStatus::Solved, std::move(solution));
      if (reasoning) classify(node_conflicts);
    }
    for (Child& child : children) {
      const auto count = std::uint32_t(child.conflicts.size());
      const long long f = std::max(child.cost, nodes[id].f);
      nodes.push_back(Node{id, child.constraint, child.path, child.cost, f,
                           std::move(child.conflicts), std::move(child.adopted)});
      open.push({f, params_.conflict_ties ? count : 0, std::uint32_t(nodes.size() - 1)});
      ++stats.hl_generated;
    }
  }
  return session.finish(cut ? SolveStatus::Exhausted : SolveStatus::Infeasible);
}

}  // namespace mrmp
