#include "mrmp/solvers/team_view.hpp"

#include <algorithm>

namespace mrmp {

TeamView::TeamView(const ConflictChecker& conflicts, const Instance& instance, bool avoidance)
    : conflicts_(conflicts),
      instance_(instance),
      avoidance_(avoidance),
      type_(instance.size()),
      path_id_(instance.size(), kNoPath),
      in_table_(instance.size(), 0) {
  std::vector<std::uint32_t> seen;  // robot types, in order of first agent
  for (AgentId a = 0; a < instance.size(); ++a) {
    const std::uint32_t t = conflicts.robotType(a);
    const auto it = std::find(seen.begin(), seen.end(), t);
    type_[a] = std::uint32_t(it - seen.begin());
    if (it == seen.end()) {
      seen.push_back(t);
      views_.push_back(View{a, std::vector<std::vector<Reservation>>(instance.size()), {}});
    }
  }
}

void TeamView::set(AgentId b, std::uint32_t id, const Path& path) {
  if (path_id_[b] == id) {
    resume(b);
    return;
  }
  for (std::uint32_t k = 0; k < views_.size(); ++k) {
    View& v = views_[k];
    std::vector<Reservation>& r = v.reservations[b];
    // Only the view of b's own type leaves b out while suspended.
    const bool in_table = path_id_[b] != kNoPath && (k != type_[b] || in_table_[b]);
    if (avoidance_ && in_table) v.table.remove(r);
    r.clear();
    reservationsFor(conflicts_, v.representative, b, instance_.roadmap(b), path, r);
    if (avoidance_) v.table.add(r);
  }
  path_id_[b] = id;
  in_table_[b] = 1;
}

void TeamView::suspend(AgentId b) {
  if (!in_table_[b]) return;
  if (avoidance_) views_[type_[b]].table.remove(views_[type_[b]].reservations[b]);
  in_table_[b] = 0;
}

void TeamView::resume(AgentId b) {
  if (in_table_[b] || path_id_[b] == kNoPath) return;
  if (avoidance_) views_[type_[b]].table.add(views_[type_[b]].reservations[b]);
  in_table_[b] = 1;
}

}  // namespace mrmp
