// The places of one robot type for the conflict tables: indices, poses at the start, middle and
// end of each motion, the states a motion starts and ends at, and the bounding discs of the
// broadphase.

#include "mrmp/envs/roadmap_conflict_places.hpp"

#include <algorithm>
#include <cmath>

#include "mrmp/error.hpp"

namespace mrmp::detail {
namespace {

bool samePose(const Pose2& a, const Pose2& b) { return a.x == b.x && a.y == b.y && a.yaw == b.yaw; }

// Configuration of place p of roadmap r at fraction `frac` of its timestep (0 for states).
std::vector<double> config(const Roadmap& r, const Place& p, double frac) {
  std::vector<double> c(r.dimension());
  if (p.atVertex()) {
    std::copy(r.config(p.vertex), r.config(p.vertex) + c.size(), c.begin());
  } else {
    r.interpolate(p.edge, (p.step + frac) / r.duration(p.edge), c.data());
  }
  return c;
}

}  // namespace

void enumeratePlaces(RoadmapPlaces& t, EdgeCheck edge_check, const Termination* termination) {
  throwIfStopped(termination, kConflictTablesStep);
  const Roadmap& r = *t.roadmap;
  const auto nv = std::uint32_t(r.numVertices());
  t.interior_offset.resize(r.numEdges());
  t.step_offset.resize(r.numEdges());
  std::uint32_t interior = nv, steps = nv;
  for (EdgeId e = 0; e < r.numEdges(); ++e) {
    t.interior_offset[e] = interior;
    t.step_offset[e] = steps;
    interior += std::uint32_t(r.duration(e) - 1);
    steps += std::uint32_t(r.duration(e));
  }
  t.num_states = interior;
  t.num_motions = steps;
  t.state_place.resize(interior);
  t.motion_place.resize(steps);
  for (VertexId v = 0; v < nv; ++v) t.state_place[v] = t.motion_place[v] = vertexPlace(v);
  for (EdgeId e = 0; e < r.numEdges(); ++e) {
    for (Timestep k = 1; k < r.duration(e); ++k) {
      t.state_place[t.interior_offset[e] + k - 1] = Place{r.source(e), e, k};
    }
    for (Timestep k = 0; k < r.duration(e); ++k) {
      t.motion_place[t.step_offset[e] + k] = Place{r.source(e), e, k};
    }
  }
  const double radius = t.body->radius();
  // The state at the start (end: 1) of motion p, when its pose is exactly the one sweptCollide
  // tests there (`pose`, interpolated).
  auto stateAt = [&](const Place& p, int end, const Pose2& pose) {
    Place q = p;
    if (!p.atVertex()) {
      q.step += end;
      if (q.step == 0) {
        q = vertexPlace(r.source(p.edge));
      } else if (q.step == r.duration(p.edge)) {
        q = vertexPlace(r.target(p.edge));
      }
    }
    const std::uint32_t s = t.stateIndex(q);
    return samePose(t.state_pose[s], pose) ? s : kNoState;
  };
  for (const Place& p : t.state_place) {
    if ((t.state_pose.size() & 0xffff) == 0) throwIfStopped(termination, kConflictTablesStep);
    t.state_pose.push_back(t.body->pose(config(r, p, 0.0).data()));
    t.state_disc.push_back({t.state_pose.back().x, t.state_pose.back().y, radius});
  }
  for (const Place& p : t.motion_place) {
    if ((t.motion_from.size() & 0xffff) == 0) throwIfStopped(termination, kConflictTablesStep);
    const Pose2 a = t.body->pose(config(r, p, 0.0).data());
    const Pose2 m = t.body->pose(config(r, p, 0.5).data());
    const Pose2 b = t.body->pose(config(r, p, 1.0).data());
    t.from_state.push_back(stateAt(p, 0, interpolate(a, b, 0.0)));
    t.to_state.push_back(stateAt(p, 1, interpolate(a, b, 1.0)));
    t.motion_from.push_back(a);
    t.motion_mid.push_back(m);
    t.motion_to.push_back(b);
    const double half = 0.5 * std::hypot(b.x - a.x, b.y - a.y);
    t.motion_disc.push_back(
        {(a.x + b.x) / 2, (a.y + b.y) / 2, radius + (edge_check == EdgeCheck::Swept ? half : 0.0)});
  }
}

}  // namespace mrmp::detail
