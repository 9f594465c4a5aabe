#pragma once
/// \file
/// Conflict classification and admissible high-level heuristics for CBS, from MDDs.
///
/// Boyarski et al., "ICBS: Improved Conflict-Based Search Algorithm for Multi-Agent
/// Pathfinding", IJCAI 2015 (cardinal conflicts); Felner et al., "Adding Heuristics to
/// Conflict-Based Search for Multi-Agent Path Finding", ICAPS 2018 (CG); Li et al., "Improved
/// Heuristics for Multi-Agent Path Finding with Conflict-Based Search", IJCAI 2019 (DG, WDG).
///
/// WDG: each edge (a, b) of the dependency graph weighs the least rise of cost(a) + cost(b)
/// that makes the two agents' paths conflict-free under both agents' constraints of the node,
/// found by a two-agent CBS (best first on cost(a) + cost(b), splitting on their first conflict
/// as CbsSolver does, the low level of the search). Every solution below the node has a and b
/// conflict-free and meeting at least these constraints, so each weight is a lower bound; when
/// the two-agent search runs out of its node budget, the weight is the least cost of its open
/// nodes less the pair's cost (a lower bound, as every solution of the pair lies below one of
/// them), at least 1 (dependent agents); when a low-level search of it was cut or stopped, 1.
/// h is then the minimum edge-weighted vertex cover (integers x_a >= 0 with x_a + x_b >= w_ab,
/// least sum): any solution below the node raises each agent's cost by some x_a meeting these
/// inequalities. It is exact per connected component of up to kWvcExactVertices agents, and a
/// lower bound (the larger of a weighted matching and the unweighted cover) otherwise.

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

#include "mrmp/conflict.hpp"
#include "mrmp/conflict_checker.hpp"
#include "mrmp/instance.hpp"
#include "mrmp/solvers/constraint_table.hpp"
#include "mrmp/solvers/detail/flat_hash.hpp"
#include "mrmp/solvers/distance_table.hpp"
#include "mrmp/solvers/mdd.hpp"
#include "mrmp/solvers/space_time_astar.hpp"

namespace mrmp {

/// A high-level heuristic of CBS: a lower bound on how much a constraint-tree node's sum of
/// costs must still rise.
enum class CbsHeuristic : std::uint8_t {
  None,  ///< h = 0
  Cg,    ///< minimum vertex cover of the cardinal-conflict graph (Felner et al. 2018)
  Dg,    ///< minimum vertex cover of the pairwise dependency graph (Li et al. 2019)
  Wdg,   ///< minimum weighted vertex cover of the weighted dependency graph (Li et al. 2019)
};

/// The parameter text of a heuristic ("none", "cg", "dg", "wdg").
const char* toString(CbsHeuristic h) noexcept;
/// Reads a heuristic name; throws InputError naming `key` for an unknown one.
CbsHeuristic parseCbsHeuristic(const std::string& key, const std::string& value);

namespace detail {

/// How a conflict constrains the two agents' costs.
enum class Cardinality : std::uint8_t {
  Cardinal,      ///< either child has a higher cost
  SemiCardinal,  ///< exactly one child has a higher cost
  NonCardinal,   ///< neither child's cost needs to rise
};

/// Size of a minimum vertex cover of the graph with `edges` (vertex ids of any range), found by
/// iterative deepening; when `budget` search steps do not suffice, the largest size proven
/// necessary (still a lower bound).
long long minimumVertexCover(const std::vector<std::pair<AgentId, AgentId>>& edges,
                             std::uint64_t budget = 1u << 16);

/// Components of at most this many vertices get an exact weighted vertex cover.
constexpr std::size_t kWvcExactVertices = 12;

/// A lower bound on the minimum edge-weighted vertex cover of `edges` ((u, v), w_uv >= 0): the
/// least sum of integers x >= 0 with x_u + x_v >= w_uv for every edge. Exact for connected
/// components of at most kWvcExactVertices vertices when `budget` search steps per component
/// suffice; otherwise that component counts the larger of a greedy weighted matching and the
/// unweighted minimum vertex cover of its positive edges (both lower bounds).
long long minimumWeightedVertexCover(
    const std::vector<std::tuple<AgentId, AgentId, long long>>& edges,
    std::uint64_t budget = 1u << 16);

/// Which places of two agents collide, from ConflictChecker::conflictingStates / Motions,
/// remembered per pair of robot types (ConflictChecker::robotType) so that the checker is asked
/// once per place.
class PlaceCollisions {
 public:
  explicit PlaceCollisions(const ConflictChecker& checker) : checker_(checker) {}
  /// Whether agent a at `pa` and agent b at `pb` collide (`motion`: places over [t, t+1]).
  bool collide(AgentId a, const Place& pa, AgentId b, const Place& pb, bool motion);
  /// Places remembered (a size for a memory budget).
  std::size_t size() const noexcept { return keys_.size(); }
  /// Forgets everything.
  void clear();

 private:
  const ConflictChecker& checker_;
  std::map<std::tuple<std::uint32_t, std::uint32_t, bool>, std::unique_ptr<FlatMap64>> index_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> ranges_;  // into keys_, sorted
  std::vector<std::uint64_t> keys_;
  std::vector<Place> out_;
};

/// Whether agents a and b, each on some path of its MDD, always conflict: true when no pair of
/// paths of `ma` and `mb` is conflict-free (they are dependent); false when one is, or when
/// `budget` joint moves did not suffice to decide (an admissible answer).
bool mddsAlwaysConflict(PlaceCollisions& collisions, const Roadmap& roadmap_a, AgentId a,
                        const Mdd& ma, const Roadmap& roadmap_b, AgentId b, const Mdd& mb,
                        std::uint64_t budget = 1u << 18);

/// The MDDs of one CBS search and what CBS derives from them: conflict cardinality and the
/// heuristic of a node. An agent's constraints at a constraint-tree node are those of the
/// deepest node on its way to the root that constrains the agent (its "constraint node"; 0, the
/// root, for none), so MDDs and pairwise answers are cached under (agent, constraint node).
class CbsReasoner {
 public:
  /// Fills `table` (reset to agent's goal) with the agent's constraints of a constraint node.
  using TableFiller = std::function<void(AgentId, std::uint32_t, ConstraintTable&)>;
  /// The low level: an optimal path of an agent under a table reset to its goal.
  using Planner = std::function<LowLevelResult(AgentId, const ConstraintTable&)>;

  /// High-level nodes a two-agent CBS of the WDG may expand per pair, by default.
  static constexpr std::uint64_t kDefaultPairNodeBudget = 4;

  /// A reasoner for `instance`, with each agent's distance table given by `distances`;
  /// `plan` (needed by CbsHeuristic::Wdg only; without it every WDG weight is 1) runs the low
  /// level.
  CbsReasoner(const Instance& instance, const ConflictChecker& checker,
              std::function<const DistanceTable&(AgentId)> distances, TableFiller fill,
              Planner plan = {});

  /// The MDD of agent `a` at constraint node `cnode`, whose optimal cost is `cost`. Valid until
  /// the next call of startNode().
  const Mdd& mdd(AgentId a, std::uint32_t cnode, Timestep cost);

  /// Sets the high-level nodes a two-agent CBS of the WDG may expand per pair (>= 1); when they
  /// run out, the pair's weight is the least cost of its open list over the root's (at least 1).
  void setPairNodeBudget(std::uint64_t nodes) noexcept { pair_nodes_ = nodes < 1 ? 1 : nodes; }

  /// Drops cached MDDs when they have grown past a memory budget; call between nodes.
  void startNode();

  /// The cardinality of conflict `c` given both agents' MDDs.
  static Cardinality classify(const Conflict& c, const Mdd& ma, const Mdd& mb) noexcept;

  /// The WDG weight of dependent agents a and b at constraint nodes `na`, `nb`, whose current
  /// costs add up to `cost`: a lower bound, at least 1, on the rise of their sum of costs (see
  /// the file comment), from a cached lower bound on the pair's least sum of costs under their
  /// constraints at na and nb. (An agent's cost may exceed its optimum under those constraints
  /// when a node below them adds constraints on it without being its constraint node, as a
  /// disjoint split's positive constraint does for the other agents.)
  long long pairWeight(AgentId a, std::uint32_t na, AgentId b, std::uint32_t nb, long long cost);

  /// The heuristic of a node whose conflicts (one per pair of agents) are `conflicts`, with
  /// cardinalities `classes`; `cnode(a)` and `cost(a)` give agent a's constraint node and cost.
  long long heuristic(CbsHeuristic kind, const std::vector<Conflict>& conflicts,
                      const std::vector<Cardinality>& classes,
                      const std::function<std::uint32_t(AgentId)>& cnode,
                      const std::function<Timestep(AgentId)>& cost);

 private:
  const Instance& instance_;
  const ConflictChecker& checker_;
  std::function<const DistanceTable&(AgentId)> distances_;
  TableFiller fill_;
  ConstraintTable table_;
  std::unordered_map<std::uint64_t, std::unique_ptr<Mdd>> mdds_;
  std::size_t mdd_size_ = 0;
  PlaceCollisions collisions_;
  // (a, its constraint node, its cost, b, ...): whether the two agents' MDDs always conflict.
  std::map<std::tuple<AgentId, std::uint32_t, Timestep, AgentId, std::uint32_t, Timestep>, bool>
      dependent_;
  Planner plan_;
  std::map<std::tuple<AgentId, std::uint32_t, AgentId, std::uint32_t>, long long> weights_;
  std::uint64_t pair_nodes_ = kDefaultPairNodeBudget;
};

}  // namespace detail
}  // namespace mrmp
