// The test of one pair of places of two robot types for the conflict tables: cheap proofs that
// the pair stays apart first, the robots' geometry (FCL) last.

#include "mrmp/envs/roadmap_conflict_pairs.hpp"

#include <algorithm>

namespace mrmp::detail {

TypePair::TypePair(const RoadmapPlaces& ta, const RoadmapPlaces& tb, EdgeCheck check)
    : a(ta),
      b(tb),
      body_a(ta.body->robotBody()),
      body_b(tb.body->robotBody()),
      outline_a(body_a),
      outline_b(body_b),
      reach(ta.body->radius() + tb.body->radius()),
      same(&ta == &tb),
      edge_check(check) {}

bool statesCollide(const TypePair& p, std::uint32_t i, std::uint32_t j) {
  const Pose2& pa = p.a.state_pose[i];
  const Pose2& pb = p.b.state_pose[j];
  return !surelyApart(p.outline_a, pa, p.outline_b, pb) && collide(p.body_a, pa, p.body_b, pb);
}

bool motionsCollide(const TypePair& p, std::uint32_t i, std::uint32_t j,
                    const ConflictTable& states) {
  const RoadmapPlaces& A = p.a;
  const RoadmapPlaces& B = p.b;
  if (p.edge_check == EdgeCheck::Midpoint) {
    const Pose2& ma = A.motion_mid[i];
    const Pose2& mb = B.motion_mid[j];
    return !surelyApart(p.outline_a, ma, p.outline_b, mb) && collide(p.body_a, ma, p.body_b, mb);
  }
  const Pose2& a0 = A.motion_from[i];
  const Pose2& a1 = A.motion_to[i];
  const Pose2& b0 = B.motion_from[j];
  const Pose2& b1 = B.motion_to[j];
  // The robots stay within `reach` of their moving centres: skip pairs whose centres never come
  // that close during the step.
  const double dx = b0.x - a0.x, dy = b0.y - a0.y;
  const double wx = (b1.x - b0.x) - (a1.x - a0.x);
  const double wy = (b1.y - b0.y) - (a1.y - a0.y);
  const double ww = wx * wx + wy * wy;
  const double s = ww > 0 ? std::clamp(-(dx * wx + dy * wy) / ww, 0.0, 1.0) : 0.0;
  const double ex = dx + s * wx, ey = dy + s * wy;
  if (ex * ex + ey * ey > p.reach * p.reach) return false;
  // sweptCollide is true when the motions collide at their start or end, which are states of
  // the table: look them up when the table holds exactly that test (the same poses; for one type
  // with itself, the pair in the order it was tested).
  auto statesHit = [&](std::uint32_t x, std::uint32_t y) {
    if (x == kNoState || y == kNoState || (p.same && y < x)) return false;
    return ConflictTable::contains(states.state_offsets, states.state_hits, x, y);
  };
  if (statesHit(A.from_state[i], B.from_state[j]) || statesHit(A.to_state[i], B.to_state[j])) {
    return true;
  }
  return sweptCollide(p.body_a, p.outline_a, a0, a1, p.body_b, p.outline_b, b0, b1);
}

}  // namespace mrmp::detail
