#include "mrmp/validate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace mrmp {
namespace {

// Discs of radius 0.3 among disc obstacles, with exact arithmetic; touching robots are fine,
// touching obstacles is not. Swept checks sample densely (enough for these tests).
class Discs : public GeometricModel {
 public:
  std::vector<std::array<double, 3>> obstacles;  // x, y, r
  bool isFree(AgentId, const double* c) const override {
    for (const auto& o : obstacles) {
      if (std::hypot(c[0] - o[0], c[1] - o[1]) <= o[2] + kR) return false;
    }
    return true;
  }
  bool isMotionFree(AgentId a, const double* c0, const double* c1) const override {
    for (int i = 0; i <= 1000; ++i) {
      const double s = i / 1000.0,
                   c[2] = {c0[0] + s * (c1[0] - c0[0]), c0[1] + s * (c1[1] - c0[1])};
      if (!isFree(a, c)) return false;
    }
    return true;
  }
  bool overlap(AgentId, const double* a, AgentId, const double* b) const override {
    return std::hypot(a[0] - b[0], a[1] - b[1]) < 2 * kR - 1e-9;
  }
  bool motionsOverlap(AgentId x, const double* a0, const double* a1, AgentId y, const double* b0,
                      const double* b1) const override {
    for (int i = 0; i <= 1000; ++i) {
      const double s = i / 1000.0;
      const double a[2] = {a0[0] + s * (a1[0] - a0[0]), a0[1] + s * (a1[1] - a0[1])};
      const double b[2] = {b0[0] + s * (b1[0] - b0[0]), b0[1] + s * (b1[1] - b0[1])};
      if (overlap(x, a, y, b)) return true;
    }
    return false;
  }
  double boundingRadius(AgentId) const override { return kR; }
  static constexpr double kR = 0.3;
};

// A 4 x 3 grid of vertices 1 apart, 4-connected.
std::shared_ptr<const Roadmap> grid() {
  RoadmapBuilder b(ConfigSpace::R2);
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 4; ++x) {
      const double c[2] = {double(x), double(y)};
      b.addVertex(c);
    }
  }
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 4; ++x) {
      if (x + 1 < 4) b.addEdge(VertexId(y * 4 + x), VertexId(y * 4 + x + 1));
      if (y + 1 < 3) b.addEdge(VertexId(y * 4 + x), VertexId((y + 1) * 4 + x));
    }
  }
  return std::make_shared<const Roadmap>(std::move(b).build());
}

Instance two(VertexId s0, VertexId g0, VertexId s1, VertexId g1) {
  const auto r = grid();
  Instance inst;
  inst.agents = {{r, s0, g0, "a"}, {r, s1, g1, "b"}};
  return inst;
}

TEST(Validate, AcceptsAValidPlan) {
  const Instance inst = two(0, 3, 8, 11);
  const Solution sol = {{{0, 0}, {1, 1}, {2, 2}, {3, 3}}, {{8, 0}, {9, 1}, {10, 2}, {11, 3}}};
  Discs geo;
  EXPECT_TRUE(validateSolution(inst, sol, geo).valid);
}

TEST(Validate, NamesEachKindOfViolation) {
  Discs geo;
  const Instance inst = two(0, 3, 8, 11);
  auto check = [&](const Solution& s, const std::string& needle, ValidationOptions o = {}) {
    const ValidationResult r = validateSolution(inst, s, geo, o);
    EXPECT_FALSE(r.valid);
    EXPECT_NE(r.violation.find(needle), std::string::npos) << r.violation;
  };
  const Path ok1 = {{8, 0}, {9, 1}, {10, 2}, {11, 3}};
  check({{{0, 0}, {1, 1}}}, "1 paths for 2 agents");
  check({{{1, 0}, {2, 1}, {3, 2}}, ok1}, "does not start at its start");
  check({{{0, 0}, {1, 1}}, ok1}, "does not end at its goal");
  check({{{0, 0}, {2, 1}, {3, 2}}, ok1}, "non-edge");
  check({{{0, 0}, {1, 2}, {2, 3}, {3, 4}}, ok1}, "duration");
  check({{{0, 0}, {0, 2}, {1, 3}, {2, 4}, {3, 5}}, ok1}, "waits 2 timesteps");
  // Collisions: the same vertex at the same time, and a swap.
  const Instance cross = two(0, 2, 2, 0);
  EXPECT_FALSE(
      validateSolution(cross, {{{0, 0}, {1, 1}, {2, 2}}, {{2, 0}, {1, 1}, {0, 2}}}, geo).valid);
  const auto swap = validateSolution(two(1, 2, 2, 1), {{{1, 0}, {2, 1}}, {{2, 0}, {1, 1}}}, geo);
  EXPECT_FALSE(swap.valid);
  EXPECT_NE(swap.violation.find("between times 0 and 1"), std::string::npos) << swap.violation;
  // An agent resting at its goal still occupies it.
  const auto rest = validateSolution(
      two(1, 2, 0, 3), {{{1, 0}, {2, 1}}, {{0, 0}, {0, 1}, {1, 2}, {2, 3}, {3, 4}}}, geo);
  EXPECT_FALSE(rest.valid);
  EXPECT_NE(rest.violation.find("between times 2 and 3"), std::string::npos) << rest.violation;
  // Obstacles: a disc obstacle on vertex 1's way to 2.
  geo.obstacles = {{1.5, 0.0, 0.1}};
  check({{{0, 0}, {1, 1}, {2, 2}, {3, 3}}, ok1}, "obstacle");
  ValidationOptions no_obstacles;
  no_obstacles.check_obstacles = false;
  EXPECT_TRUE(
      validateSolution(inst, {{{0, 0}, {1, 1}, {2, 2}, {3, 3}}, ok1}, geo, no_obstacles).valid);
}

TEST(Validate, SweptChecksCatchWhatMidpointsMiss) {
  // Two fast robots cross paths within one timestep: a along y = 0, b along x = 2 starting a
  // little late. At the ends and at the middle of the step they are at least 0.7 apart (no
  // overlap of the 0.3 discs), but in between they come within 0.5 of each other.
  RoadmapBuilder b(ConfigSpace::R2);
  const double c[4][2] = {{0, 0}, {4, 0}, {2, -1.3}, {2, 2.7}};
  for (const auto& x : c) b.addVertex(x);
  b.addEdge(0, 1);
  b.addEdge(2, 3);
  auto r = std::make_shared<const Roadmap>(std::move(b).build());
  Instance inst;
  inst.agents = {{r, 0, 1, "a"}, {r, 2, 3, "b"}};
  const Solution sol = {{{0, 0}, {1, 1}}, {{2, 0}, {3, 1}}};
  Discs geo;
  ValidationOptions mid, swept;
  swept.edge_check = EdgeCheck::Swept;
  const auto by_midpoint = validateSolution(inst, sol, geo, mid);
  const auto by_sweep = validateSolution(inst, sol, geo, swept);
  EXPECT_TRUE(by_midpoint.valid) << by_midpoint.violation;
  EXPECT_FALSE(by_sweep.valid);
  EXPECT_NE(by_sweep.violation.find("between times 0 and 1"), std::string::npos);
}

}  // namespace
}  // namespace mrmp
