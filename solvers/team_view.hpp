#pragma once
/// \file
/// The current paths of a team as each robot type sees them, kept up to date incrementally.

#include <cstdint>
#include <vector>

#include "mrmp/conflict_checker.hpp"
#include "mrmp/instance.hpp"
#include "mrmp/solvers/conflict_avoidance_table.hpp"
#include "mrmp/solvers/reservation.hpp"

namespace mrmp {

/// One current path per agent (or none), and for every robot type of the team
/// (ConflictChecker::robotType) the reservations of each of those paths and, optionally, a
/// conflict avoidance table of all of them. Changing one agent's path recomputes that agent's
/// reservations only, so solvers that move between similar sets of paths (the nodes of a
/// search tree) pay for what changed, not for the whole team.
class TeamView {
 public:
  static constexpr std::uint32_t kNoPath = std::uint32_t(-1);

  /// A view of no paths. `avoidance`: whether to keep the avoidance tables.
  TeamView(const ConflictChecker& conflicts, const Instance& instance, bool avoidance);

  /// Makes `path` agent b's current path; `id` names it (equal ids mean equal paths), so
  /// setting the current path again costs nothing.
  void set(AgentId b, std::uint32_t id, const Path& path);
  /// The id of agent b's current path (kNoPath if none).
  std::uint32_t pathId(AgentId b) const noexcept { return path_id_[b]; }

  /// Leaves agent b's current path out of the avoidance table of b's own robot type (the one b's
  /// searches use) until resume(b) or set(b, ...).
  void suspend(AgentId b);
  /// Undoes suspend(b).
  void resume(AgentId b);

  /// What an agent of self's type must avoid so as not to collide with agent b on its current
  /// path (reservationsFor).
  const std::vector<Reservation>& reservations(AgentId self, AgentId b) const {
    return views_[type_[self]].reservations[b];
  }
  /// Avoidance table, for an agent of self's type, of the current paths of every agent but the
  /// suspended ones of that type; nullptr when the view keeps none.
  const ConflictAvoidanceTable* avoidance(AgentId self) const {
    return avoidance_ ? &views_[type_[self]].table : nullptr;
  }

 private:
  struct View {
    AgentId representative;  // an agent of this type
    std::vector<std::vector<Reservation>> reservations;
    ConflictAvoidanceTable table;
  };

  const ConflictChecker& conflicts_;
  const Instance& instance_;
  bool avoidance_;
  std::vector<std::uint32_t> type_;  // agent -> index into views_
  std::vector<View> views_;
  std::vector<std::uint32_t> path_id_;
  std::vector<char> in_table_;
};

}  // namespace mrmp
