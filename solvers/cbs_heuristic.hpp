#pragma once
/// \file
/// Conflict classification and admissible high-level heuristics for CBS, from MDDs.
///
/// Boyarski et al., "ICBS: Improved Conflict-Based Search Algorithm for Multi-Agent
/// Pathfinding", IJCAI 2015 (cardinal conflicts); Felner et al., "Adding Heuristics to
/// Conflict-Based Search for Multi-Agent Path Finding", ICAPS 2018 (CG); Li et al., "Improved
/// Heuristics for Multi-Agent Path Finding with Conflict-Based Search", IJCAI 2019 (DG).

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

namespace mrmp {

/// A high-level heuristic of CBS: a lower bound on how much a constraint-tree node's sum of
/// costs must still rise.
enum class CbsHeuristic : std::uint8_t {
  None,  ///< h = 0
  Cg,    ///< minimum vertex cover of the cardinal-conflict graph (Felner et al. 2018)
  Dg,    ///< minimum vertex cover of the pairwise dependency graph (Li et al. 2019)
};

/// The parameter text of a heuristic ("none", "cg", "dg").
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

  /// A reasoner for `instance`, with each agent's distance table given by `distances`.
  CbsReasoner(const Instance& instance, const ConflictChecker& checker,
              std::function<const DistanceTable&(AgentId)> distances, TableFiller fill);

  /// The MDD of agent `a` at constraint node `cnode`, whose optimal cost is `cost`. Valid until
  /// the next call of startNode().
  const Mdd& mdd(AgentId a, std::uint32_t cnode, Timestep cost);

  /// Drops cached MDDs when they have grown past a memory budget; call between nodes.
  void startNode();

  /// The cardinality of conflict `c` given both agents' MDDs.
  static Cardinality classify(const Conflict& c, const Mdd& ma, const Mdd& mb) noexcept;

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
  std::map<std::tuple<AgentId, std::uint32_t, AgentId, std::uint32_t>, bool> dependent_;
};

}  // namespace detail
}  // namespace mrmp
