#include "mrmp/solvers/distance_table.hpp"

#include <functional>
#include <queue>

#include "mrmp/error.hpp"

namespace mrmp {

namespace {

constexpr const char* kStep = "distance table";
constexpr std::size_t kCheckEvery = 65536;  // vertices between two termination checks

}  // namespace

DistanceTable::DistanceTable(const Roadmap& roadmap, VertexId goal, const Termination* termination)
    : goal_(goal), dist_(roadmap.numVertices(), kUnreachable) {
  dist_[goal] = 0;
  if (roadmap.unitDurations()) {
    std::vector<VertexId> queue;
    queue.reserve(roadmap.numVertices());
    queue.push_back(goal);
    for (std::size_t head = 0; head < queue.size(); ++head) {
      if (head % kCheckEvery == 0) throwIfStopped(termination, kStep);
      const VertexId v = queue[head];
      for (EdgeId e = roadmap.edgesBegin(v); e < roadmap.edgesEnd(v); ++e) {
        const VertexId u = roadmap.target(e);
        if (dist_[u] == kUnreachable) {
          dist_[u] = dist_[v] + 1;
          queue.push_back(u);
        }
      }
    }
    return;
  }
  using Item = std::pair<Timestep, VertexId>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  open.push({0, goal});
  for (std::size_t popped = 0; !open.empty(); ++popped) {
    if (popped % kCheckEvery == 0) throwIfStopped(termination, kStep);
    const auto [d, v] = open.top();
    open.pop();
    if (d != dist_[v]) continue;
    for (EdgeId e = roadmap.edgesBegin(v); e < roadmap.edgesEnd(v); ++e) {
      const VertexId u = roadmap.target(e);
      const Timestep nd = d + roadmap.duration(e);
      if (nd < dist_[u]) {
        dist_[u] = nd;
        open.push({nd, u});
      }
    }
  }
}

std::shared_ptr<const DistanceTable> DistanceCache::get(const Roadmap& roadmap, VertexId goal,
                                                        const Termination* termination) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = tables_.find({&roadmap, goal});
    if (it != tables_.end()) return it->second;
  }
  auto table = std::make_shared<const DistanceTable>(roadmap, goal, termination);
  std::lock_guard<std::mutex> lock(mutex_);
  return tables_.emplace(std::make_pair(&roadmap, goal), std::move(table)).first->second;
}

std::size_t DistanceCache::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return tables_.size();
}

void DistanceCache::clear() {
  std::lock_guard<std::mutex> lock(mutex_);
  tables_.clear();
}

}  // namespace mrmp
