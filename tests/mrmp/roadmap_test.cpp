#include "mrmp/roadmap.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "mrmp/path.hpp"

namespace mrmp {
namespace {

Roadmap square() {
  // 0 - 1
  // |   |
  // 3 - 2, plus a long diagonal 0 - 2 of duration 3.
  RoadmapBuilder b(ConfigSpace::R2);
  const double c[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (const auto& x : c) b.addVertex(x);
  b.addEdge(0, 1);
  b.addEdge(1, 2);
  b.addEdge(2, 3);
  b.addEdge(3, 0);
  b.addEdge(0, 2, 3);
  b.addEdge(2, 0, 5);  // duplicate: the shorter duration stays
  return std::move(b).build();
}

TEST(Roadmap, CompressedRowsAreSymmetricAndSorted) {
  const Roadmap r = square();
  EXPECT_EQ(r.numVertices(), 4u);
  EXPECT_EQ(r.numEdges(), 10u);
  EXPECT_EQ(r.degree(0), 3u);
  for (EdgeId e = 0; e < r.numEdges(); ++e) {
    const EdgeId back = r.reverse(e);
    ASSERT_NE(back, kNoEdge);
    EXPECT_EQ(r.source(back), r.target(e));
    EXPECT_EQ(r.duration(back), r.duration(e));
  }
  EXPECT_EQ(r.duration(r.findEdge(0, 2)), 3);
  EXPECT_EQ(r.findEdge(1, 3), kNoEdge);
  EXPECT_FALSE(r.unitDurations());
  EXPECT_EQ(r.maxDuration(), 3);
}

TEST(Roadmap, BuilderRejectsBadEdges) {
  RoadmapBuilder b(ConfigSpace::R2);
  const double c[2] = {0, 0};
  b.addVertex(c);
  b.addVertex(c);
  EXPECT_THROW(b.addEdge(0, 0), std::invalid_argument);
  EXPECT_THROW(b.addEdge(0, 5), std::invalid_argument);
  EXPECT_THROW(b.addEdge(0, 1, 0), std::invalid_argument);
}

TEST(Roadmap, Se2InterpolationTakesTheShorterArc) {
  RoadmapBuilder b(ConfigSpace::SE2);
  const double a[3] = {0, 0, 3.0}, c[3] = {2, 0, -3.0};
  b.addVertex(a);
  b.addVertex(c);
  b.addEdge(0, 1, 2);
  const Roadmap r = std::move(b).build();
  double mid[3];
  r.interpolate(r.findEdge(0, 1), 0.5, mid);
  EXPECT_DOUBLE_EQ(mid[0], 1.0);
  // From 3.0 to -3.0 the short way passes through pi.
  EXPECT_NEAR(std::abs(mid[2]), 3.14159265358979, 1e-9);
}

TEST(Roadmap, LatticeLookups) {
  RoadmapBuilder b(ConfigSpace::R2);
  LatticeInfo info;
  info.width = 3;
  info.height = 2;
  b.setLattice(info);
  const double c[2] = {0, 0};
  b.addLatticeVertex(0, 0, c);
  b.addLatticeVertex(2, 0, c);
  b.addLatticeVertex(1, 1, c);
  EXPECT_THROW(b.addLatticeVertex(0, 1, c), std::invalid_argument);  // out of row-major order
  const Roadmap r = std::move(b).build();
  EXPECT_EQ(r.latticeVertex(2, 0), 1u);
  EXPECT_EQ(r.latticeVertex(1, 1), 2u);
  EXPECT_EQ(r.latticeVertex(1, 0), kNoVertex);
  EXPECT_EQ(r.latticeVertex(-1, 0), kNoVertex);
  EXPECT_EQ(r.latticeVertex(0, 7), kNoVertex);
}

TEST(Path, ArrivalTrimsAndExpansion) {
  const Roadmap r = square();
  Path p = {{0, 0}, {2, 3}, {2, 4}, {2, 5}};  // the long edge, then waits
  EXPECT_EQ(arrivalTime(p), 3);
  EXPECT_EQ(endTime(p), 5);
  std::vector<Place> states, motions;
  expandPath(r, p, 6, states, motions);
  EXPECT_EQ(states[0], vertexPlace(0));
  EXPECT_EQ(states[1].edge, r.findEdge(0, 2));
  EXPECT_EQ(states[1].step, 1);
  EXPECT_EQ(states[2].step, 2);
  EXPECT_EQ(states[3], vertexPlace(2));
  EXPECT_EQ(motions[2].step, 2);
  EXPECT_EQ(motions[6], vertexPlace(2));
  PathCursor cur(r, p);
  EXPECT_EQ(cur.stateAt(1), states[1]);
  EXPECT_EQ(cur.motionAt(2), motions[2]);
  EXPECT_EQ(cur.stateAt(9), vertexPlace(2));
  trimTrailingWaits(p);
  EXPECT_EQ(p.size(), 2u);
  EXPECT_EQ(sumOfCosts({p, {{1, 0}}}), 3);
  // A move that is no edge, or an edge with the wrong duration, is rejected.
  EXPECT_THROW(expandPath(r, {{1, 0}, {3, 1}}, 2, states, motions), std::invalid_argument);
  EXPECT_THROW(expandPath(r, {{0, 0}, {2, 1}}, 2, states, motions), std::invalid_argument);
}

}  // namespace
}  // namespace mrmp
