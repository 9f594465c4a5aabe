#include "mrmp/solvers/priority_search.hpp"

#include <algorithm>
#include <queue>

#include "mrmp/solvers/reservation.hpp"
#include "mrmp/solvers/solver_common.hpp"
#include "mrmp/solvers/team_view.hpp"

namespace mrmp::detail {
namespace {

constexpr std::uint32_t kNoParent = std::uint32_t(-1);

struct Node {
  std::uint32_t parent;
  AgentId high, low;  // the pair added over the parent: `high` before `low` (root: unused)
  std::vector<std::pair<AgentId, std::uint32_t>> replanned;  // (agent, path index)
  long long cost;
};

// The priority relation of one node as adjacency lists: above[a] are the agents directly
// before a, below[a] those directly after.
struct Priorities {
  std::vector<std::vector<AgentId>> above, below;

  explicit Priorities(std::size_t n) : above(n), below(n) {}
  void add(AgentId high, AgentId low) {
    if (std::find(below[high].begin(), below[high].end(), low) != below[high].end()) return;
    below[high].push_back(low);
    above[low].push_back(high);
  }
  // Agents reachable from `from` along `next` (excluding `from`), marked in `mark`.
  static void reach(const std::vector<std::vector<AgentId>>& next, AgentId from,
                    std::vector<char>& mark) {
    std::fill(mark.begin(), mark.end(), 0);
    std::vector<AgentId> stack{from};
    while (!stack.empty()) {
      const AgentId a = stack.back();
      stack.pop_back();
      for (AgentId b : next[a]) {
        if (!mark[b]) {
          mark[b] = 1;
          stack.push_back(b);
        }
      }
    }
  }
};

class Search {
 public:
  Search(const SolveInput& input, const PriorityOptions& options)
      : input_(input),
        order_(options.order),
        choice_(options.conflict),
        siblings_(options.order == PriorityOrder::DepthFirst ? options.siblings
                                                             : PrioritySiblings::Eager),
        restart_after_(siblings_ == PrioritySiblings::Eager
                           ? 0
                           : std::uint64_t(options.restart_per_agent) * input.instance.size()),
        session_(input, options.low_level),
        n_(AgentId(input.instance.size())),
        view_(input.conflicts, input.instance, options.avoidance_table) {}

  SolveResult run();

 private:
  // Paths of node i, as path indices per agent; with `recent`, the agents by their last
  // (re)planning along the branch, the latest first.
  void collect(std::uint32_t i, std::vector<std::uint32_t>& path_of,
               std::vector<AgentId>* recent = nullptr) const;
  // The conflict node i (paths `solution`, agents by recency `recent`) is split on: a, b.
  std::optional<Conflict> chooseConflict(const Solution& solution,
                                         const std::vector<AgentId>& recent);
  Priorities prioritiesOf(std::uint32_t i) const;
  // Builds the child of `parent` adding high before low; false when pruned.
  bool expandChild(std::uint32_t parent, const std::vector<std::uint32_t>& parent_paths,
                   AgentId high, AgentId low, Node& child, StopReason& stop);
  bool replan(AgentId a, const Priorities& pr, std::uint32_t& path_index, StopReason& stop);

  const SolveInput& input_;
  PriorityOrder order_;
  PriorityConflict choice_;
  PrioritySiblings siblings_;
  std::uint64_t restart_after_;  // expansions before the eager restart (0: none)
  SolveSession session_;
  AgentId n_;
  std::vector<Node> nodes_;
  std::vector<Path> pool_;
  ConstraintTable table_;
  TeamView view_;  // the paths of the node (or child) being worked on
  std::vector<char> mark_;
  std::vector<Conflict> found_;
};

void Search::collect(std::uint32_t i, std::vector<std::uint32_t>& path_of,
                     std::vector<AgentId>* recent) const {
  std::vector<char> have(n_, 0);
  path_of.assign(n_, 0);
  if (recent) recent->clear();
  for (;; i = nodes_[i].parent) {
    for (auto it = nodes_[i].replanned.rbegin(); it != nodes_[i].replanned.rend(); ++it) {
      if (!have[it->first]) {
        have[it->first] = 1;
        path_of[it->first] = it->second;
        if (recent) recent->push_back(it->first);
      }
    }
    if (nodes_[i].parent == kNoParent) break;
  }
}

Priorities Search::prioritiesOf(std::uint32_t i) const {
  Priorities pr(n_);
  for (; nodes_[i].parent != kNoParent; i = nodes_[i].parent) pr.add(nodes_[i].high, nodes_[i].low);
  return pr;
}

bool Search::replan(AgentId a, const Priorities& pr, std::uint32_t& path_index, StopReason& stop) {
  const Instance& inst = input_.instance;
  table_.reset(inst.agents[a].goal);
  Priorities::reach(pr.above, a, mark_);
  for (AgentId b = 0; b < n_; ++b) {
    if (mark_[b]) addReservations(view_.reservations(a, b), table_);
  }
  // The other agents are soft obstacles: ties go to paths that avoid them (entries of agents
  // above `a` are forbidden anyway).
  view_.suspend(a);
  LowLevelResult r = session_.plan(a, table_, view_.avoidance(a));
  if (r.status == LowLevelStatus::Stopped) {
    stop = input_.termination.check();
    if (stop == StopReason::None) stop = StopReason::Deadline;
    return false;
  }
  if (r.status != LowLevelStatus::Found) return false;
  pool_.push_back(std::move(r.path));
  path_index = std::uint32_t(pool_.size() - 1);
  view_.set(a, path_index, pool_.back());
  return true;
}

bool Search::expandChild(std::uint32_t parent, const std::vector<std::uint32_t>& parent_paths,
                         AgentId high, AgentId low, Node& child, StopReason& stop) {
  Priorities pr = prioritiesOf(parent);
  // A cycle: `high` already comes after `low`.
  Priorities::reach(pr.below, low, mark_);
  if (mark_[high]) return false;
  pr.add(high, low);

  // `low` and everything after it, in topological order.
  std::vector<char> affected(n_, 0);
  Priorities::reach(pr.below, low, mark_);
  for (AgentId a = 0; a < n_; ++a) affected[a] = mark_[a];
  affected[low] = 1;
  std::vector<int> indegree(n_, 0);
  for (AgentId a = 0; a < n_; ++a) {
    if (!affected[a]) continue;
    for (AgentId b : pr.above[a]) indegree[a] += affected[b] ? 1 : 0;
  }
  std::vector<AgentId> order;
  for (AgentId a = 0; a < n_; ++a) {
    if (affected[a] && indegree[a] == 0) order.push_back(a);
  }
  for (std::size_t i = 0; i < order.size(); ++i) {
    for (AgentId b : pr.below[order[i]]) {
      if (affected[b] && --indegree[b] == 0) order.push_back(b);
    }
  }

  std::vector<std::uint32_t> path_of = parent_paths;
  for (AgentId a = 0; a < n_; ++a) view_.set(a, path_of[a], pool_[path_of[a]]);
  child = Node{parent, high, low, {}, 0};
  std::vector<char> above(n_);
  for (AgentId a : order) {
    bool needs = a == low;
    if (!needs) {
      Priorities::reach(pr.above, a, mark_);
      above = mark_;
      needs = session_.timeConflicts([&] {
        for (AgentId b = 0; b < n_; ++b) {
          if (above[b] &&
              input_.conflicts.pathsConflict(a, pool_[path_of[a]], b, pool_[path_of[b]])) {
            return true;
          }
        }
        return false;
      });
    }
    if (!needs) continue;
    std::uint32_t index = 0;
    if (!replan(a, pr, index, stop)) return false;
    path_of[a] = index;
    child.replanned.emplace_back(a, index);
  }
  long long cost = 0;
  for (AgentId a = 0; a < n_; ++a) cost += arrivalTime(pool_[path_of[a]]);
  child.cost = cost;
  return true;
}

std::optional<Conflict> Search::chooseConflict(const Solution& solution,
                                               const std::vector<AgentId>& recent) {
  return session_.timeConflicts([&]() -> std::optional<Conflict> {
    std::optional<Conflict> first = input_.conflicts.firstConflict(solution);
    if (!first || choice_ == PriorityConflict::Earliest) return first;
    for (AgentId a : recent) {
      found_.clear();
      input_.conflicts.conflictsWith(solution, a, solution[a], found_);
      if (found_.empty()) continue;
      Conflict c = *std::min_element(found_.begin(), found_.end(), earlier);
      if (c.a != a) {
        std::swap(c.a, c.b);
        std::swap(c.place_a, c.place_b);
      }
      return c;
    }
    return first;
  });
}

SolveResult Search::run() {
  const Instance& inst = input_.instance;
  if (!session_.goalsReachable(nullptr)) return session_.finish(SolveStatus::Infeasible);
  mark_.assign(n_, 0);
  Node root{kNoParent, 0, 0, {}, 0};
  for (AgentId a = 0; a < n_; ++a) {
    // Each agent on its own shortest path, ties broken away from the agents before it.
    table_.reset(inst.agents[a].goal);
    LowLevelResult r = session_.plan(a, table_, view_.avoidance(a));
    if (r.status != LowLevelStatus::Found) {
      const StopReason why = input_.termination.check();
      if (why != StopReason::None) return session_.finish(statusFor(why));
      // Unconstrained and with a reachable goal, only the expansion limit can fail a search.
      return session_.finish(r.status == LowLevelStatus::ExpansionLimit ? SolveStatus::Exhausted
                                                                        : SolveStatus::Infeasible);
    }
    root.cost += arrivalTime(r.path);
    pool_.push_back(std::move(r.path));
    view_.set(a, a, pool_.back());
    root.replanned.emplace_back(a, std::uint32_t(pool_.size() - 1));
  }
  nodes_.push_back(std::move(root));
  SolveStats& stats = session_.stats();
  stats.hl_generated = 1;

  struct Entry {
    long long cost;
    std::uint32_t node;
    bool operator<(const Entry& o) const {
      if (cost != o.cost) return cost > o.cost;
      return node < o.node;
    }
  };
  // Depth first: a node, or (lazy siblings) a child of `node` not generated yet.
  struct Item {
    std::uint32_t node;
    AgentId high = 0, low = 0;
    bool pending = false;
  };
  std::priority_queue<Entry> open;  // best-first
  std::vector<Item> stack;          // depth-first
  auto push = [&](std::uint32_t id) {
    if (order_ == PriorityOrder::BestFirst) {
      open.push({nodes_[id].cost, id});
    } else {
      stack.push_back({id});
    }
  };
  auto empty = [&] { return order_ == PriorityOrder::BestFirst ? open.empty() : stack.empty(); };
  auto pop = [&] {
    std::uint32_t id;
    if (order_ == PriorityOrder::BestFirst) {
      id = open.top().node;
      open.pop();
    } else {
      id = stack.back().node;
      stack.pop_back();
    }
    return id;
  };
  push(0);

  std::vector<std::uint32_t> path_of;
  std::vector<AgentId> recent;
  Solution solution(n_);
  while (!empty()) {
    if (const StopReason why = input_.termination.check(stats.hl_expanded);
        why != StopReason::None) {
      return session_.finish(statusFor(why));
    }
    if (restart_after_ != 0 && stats.hl_expanded == restart_after_) {
      // The lazy dive found nothing: start over from the root, making both children each time.
      siblings_ = PrioritySiblings::Eager;
      stack.clear();
      nodes_.erase(nodes_.begin() + 1, nodes_.end());
      pool_.erase(pool_.begin() + n_, pool_.end());
      push(0);
    }
    std::uint32_t id;
    if (order_ == PriorityOrder::DepthFirst && stack.back().pending) {
      // Backtracking to a sibling left for later: generate it, then expand it.
      const Item item = stack.back();
      stack.pop_back();
      collect(item.node, path_of);
      Node child;
      StopReason stop = StopReason::None;
      if (!expandChild(item.node, path_of, item.high, item.low, child, stop)) {
        if (stop != StopReason::None) return session_.finish(statusFor(stop));
        continue;
      }
      nodes_.push_back(std::move(child));
      ++stats.hl_generated;
      id = std::uint32_t(nodes_.size() - 1);
    } else {
      id = pop();
    }
    ++stats.hl_expanded;
    collect(id, path_of, choice_ == PriorityConflict::Earliest ? nullptr : &recent);
    for (AgentId a = 0; a < n_; ++a) solution[a] = pool_[path_of[a]];
    const std::optional<Conflict> conflict = chooseConflict(solution, recent);
    if (!conflict) return session_.finish(SolveStatus::Solved, std::move(solution));

    std::uint32_t children[2];
    int made = 0;
    // Depth first, of two children of equal cost the second is explored first: for Newest the
    // one that keeps the recently planned agent (conflict->a) above.
    std::pair<AgentId, AgentId> pairs[2] = {{conflict->a, conflict->b}, {conflict->b, conflict->a}};
    if (choice_ == PriorityConflict::Newest) std::swap(pairs[0], pairs[1]);
    const bool one_first = siblings_ != PrioritySiblings::Eager;
    if (one_first) {
      // The preferred child first; its sibling is left for backtracking when allowed.
      Node child;
      StopReason stop = StopReason::None;
      const bool first = expandChild(id, path_of, pairs[1].first, pairs[1].second, child, stop);
      if (stop != StopReason::None) return session_.finish(statusFor(stop));
      if (first && (siblings_ == PrioritySiblings::Lazy || child.cost <= nodes_[id].cost)) {
        stack.push_back({id, pairs[0].first, pairs[0].second, true});
        nodes_.push_back(std::move(child));
        ++stats.hl_generated;
        push(std::uint32_t(nodes_.size() - 1));
        continue;
      }
      if (first) {
        nodes_.push_back(std::move(child));
        children[made++] = std::uint32_t(nodes_.size() - 1);
        ++stats.hl_generated;
      }
    }
    for (int k = 0; k < (one_first ? 1 : 2); ++k) {  // one_first: the sibling, now
      const auto [high, low] = pairs[k];
      Node child;
      StopReason stop = StopReason::None;
      if (!expandChild(id, path_of, high, low, child, stop)) {
        if (stop != StopReason::None) return session_.finish(statusFor(stop));
        continue;
      }
      nodes_.push_back(std::move(child));
      children[made++] = std::uint32_t(nodes_.size() - 1);
      ++stats.hl_generated;
    }
    if (one_first && made == 2) std::swap(children[0], children[1]);  // as Eager made them
    if (order_ == PriorityOrder::DepthFirst && made == 2 &&
        nodes_[children[0]].cost < nodes_[children[1]].cost) {
      std::swap(children[0], children[1]);  // the cheaper child is explored first
    }
    for (int i = 0; i < made; ++i) push(children[i]);
  }
  // Every priority order tried failed; the search is incomplete, so this proves nothing.
  return session_.finish(SolveStatus::Exhausted);
}

}  // namespace

SolveResult prioritySearch(const SolveInput& input, const PriorityOptions& options) {
  Search search(input, options);
  return search.run();
}

}  // namespace mrmp::detail
