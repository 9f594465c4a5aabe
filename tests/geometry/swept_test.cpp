// Swept checks against dense sampling: they must never miss a collision that sampling finds,
// and must not report collisions between motions that stay well apart.

#include "mrmp/geometry/swept.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

namespace mrmp {
namespace {

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * double(rng() >> 11) * 0x1.0p-53;
}

Pose2 randomPose(std::mt19937_64& rng, double extent, bool rotate) {
  return Pose2{uniform(rng, -extent, extent), uniform(rng, -extent, extent),
               rotate ? uniform(rng, -3.1, 3.1) : 0.0};
}

// Smallest distance over `samples` + 1 evenly spaced instants (0 when any overlaps).
double sampledClearance(const RigidBody& a, const Pose2& a0, const Pose2& a1, const RigidBody& b,
                        const Pose2& b0, const Pose2& b1, int samples) {
  double best = 1e9;
  for (int i = 0; i <= samples; ++i) {
    const double s = double(i) / samples;
    best = std::min(best, distance(a, interpolate(a0, a1, s), b, interpolate(b0, b1, s)));
  }
  return best;
}

void checkAgainstSampling(const RigidBody& a, const RigidBody& b, bool rotate, int trials,
                          std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  int hits = 0, misses = 0;
  for (int trial = 0; trial < trials; ++trial) {
    const Pose2 a0 = randomPose(rng, 1.5, rotate), a1 = randomPose(rng, 1.5, rotate);
    const Pose2 b0 = randomPose(rng, 1.5, rotate), b1 = randomPose(rng, 1.5, rotate);
    const bool swept = sweptCollide(a, a0, a1, b, b0, b1);
    const double sampled = sampledClearance(a, a0, a1, b, b0, b1, 2000);
    if (sampled <= 0.0) {
      EXPECT_TRUE(swept) << "missed a collision found by sampling, trial " << trial;
    }
    if (swept) {
      // Dense sampling at 2000 instants can miss only a brief graze; the distance it sees must
      // then be small.
      const double speed = sweepLength(a, a0, a1) + sweepLength(b, b0, b1);
      EXPECT_LE(sampled, speed / 2000.0 + 1e-6) << "false collision, trial " << trial;
    }
    (swept ? hits : misses)++;
  }
  // The random motions exercise both outcomes.
  EXPECT_GT(hits, trials / 10);
  EXPECT_GT(misses, trials / 10);
}

TEST(SweptCollide, TranslatingBoxesAgreeWithDenseSampling) {
  const RigidBody a({Shape::box(0.5, 0.5, 1.0)}, -1e-6);
  const RigidBody b({Shape::box(0.8, 0.1, 1.0)}, -1e-6);
  checkAgainstSampling(a, b, false, 300, 1);
}

TEST(SweptCollide, RotatingCompoundBodiesAgreeWithDenseSampling) {
  Eigen::Isometry3d off = Eigen::Isometry3d::Identity();
  off.translate(Eigen::Vector3d(0.3, 0.0, 0.0));
  const RigidBody a({Shape::box(0.6, 0.2, 0.5), Shape::cylinder(0.1, 0.5, off)}, -1e-6);
  const RigidBody b({Shape::box(0.1, 0.9, 0.5)}, -1e-6);
  checkAgainstSampling(a, b, true, 200, 2);
}

TEST(SweptCollide, ThinBoxesPassingThroughEachOtherAreCaught) {
  // Two 0.02-thick plates swap places head-on in one step: at every one of 10 evenly spaced
  // instants they are apart, yet they pass through each other.
  const RigidBody plate({Shape::box(0.02, 1.0, 1.0)});
  const Pose2 a0{-0.5, 0, 0}, a1{0.5, 0, 0}, b0{0.55, 0, 0}, b1{-0.45, 0, 0};
  bool sampled_hit = false;
  for (int i = 0; i < 10; ++i) {
    const double s = (i + 0.5) / 10.0;
    sampled_hit =
        sampled_hit || collide(plate, interpolate(a0, a1, s), plate, interpolate(b0, b1, s));
  }
  EXPECT_FALSE(sampled_hit);
  EXPECT_TRUE(sweptCollide(plate, a0, a1, plate, b0, b1));
}

TEST(SweptCollide, SlidingAndGrazingContactIsNotACollision) {
  const RigidBody a({Shape::box(0.5, 0.5, 1.0)}, -1e-6);
  // Side by side, touching, moving together or sliding past each other.
  EXPECT_FALSE(sweptCollide(a, {0, 0, 0}, {1, 0, 0}, a, {0, 0.5, 0}, {1, 0.5, 0}));
  EXPECT_FALSE(sweptCollide(a, {0, 0, 0}, {1, 0, 0}, a, {1, 0.5, 0}, {0, 0.5, 0}));
  // Perpendicular following: corners touch at one instant.
  EXPECT_FALSE(sweptCollide(a, {0, 0, 0}, {1, 0, 0}, a, {0, 1, 0}, {0, 0, 0}));
  // A little closer and they do collide.
  EXPECT_TRUE(sweptCollide(a, {0, 0, 0}, {1, 0, 0}, a, {1, 0.49, 0}, {0, 0.49, 0}));
}

// Narrow bodies (one with a part above the others) crossing each other's path at every instant
// of the motion, hitting or just missing: the test with outlines (which looks for a colliding
// instant between its first samples before it advances) gives exactly the answers of the plain
// test, most of them decided between the instants 0, 1/4, 1/2, 3/4 and 1.
TEST(SweptCollide, WithOutlinesCollisionsBetweenTheSamplesGiveThePlainAnswers) {
  auto wedge = std::make_shared<TriangleMesh>();
  wedge->vertices = {{0.15, 0, -0.1}, {-0.15, 0.03, -0.1}, {-0.15, -0.03, -0.1},
                     {0.15, 0, 0.1},  {-0.15, 0.03, 0.1},  {-0.15, -0.03, 0.1}};
  wedge->triangles = {{0, 2, 1}, {3, 4, 5}, {0, 1, 4}, {0, 4, 3},
                      {1, 2, 5}, {1, 5, 4}, {2, 0, 3}, {2, 3, 5}};
  const RigidBody plate({Shape::box(0.3, 0.04, 0.2)}, -1e-6);
  const RigidBody pin({Shape::cylinder(0.03, 0.2)}, -1e-6);
  const RigidBody mesh({Shape::meshShape(wedge)}, 0.0);
  // A pin above the others' heights on a short plate: its outline meets them where it cannot.
  Eigen::Isometry3d up = Eigen::Isometry3d::Identity();
  up.translate(Eigen::Vector3d(0.12, 0, 0.5));
  const RigidBody raised({Shape::box(0.1, 0.04, 0.2), Shape::cylinder(0.05, 0.2, up)}, -1e-6);
  int between = 0, misses = 0;
  for (const RigidBody* first : {&plate, &pin, &mesh, &raised}) {
    for (const RigidBody* second : {&plate, &pin, &mesh, &raised}) {
      const RigidBody& a = *first;
      const RigidBody& b = *second;
      const PlanarOutline oa(a), ob(b);
      for (int i = 1; i < 64; ++i) {
        const double t = i / 64.0 + 0.003;  // when b crosses a's path
        for (double off : {-0.3, -0.12, -0.06, -0.035, -0.01, 0.0, 0.02, 0.05, 0.09, 0.2}) {
          const Pose2 a0{-0.6, 0, 0}, a1{0.6, 0, 0.7};
          const double x = -0.6 + 1.2 * t + off;
          const Pose2 b0{x, -1.2 * t, 1.5}, b1{x, 1.2 * (1 - t), 1.9};
          const bool plain = sweptCollide(a, a0, a1, b, b0, b1);
          ASSERT_EQ(sweptCollide(a, oa, a0, a1, b, ob, b0, b1), plain)
              << "crossing at " << t << ", offset " << off;
          bool sampled = false;
          for (double s : {0.0, 0.25, 0.5, 0.75, 1.0}) {
            sampled = sampled || collide(a, interpolate(a0, a1, s), b, interpolate(b0, b1, s));
          }
          between += plain && !sampled;
          misses += !plain;
        }
      }
    }
  }
  EXPECT_GT(between, 500);
  EXPECT_GT(misses, 500);
}

TEST(SweptCollide, ObstaclesAlongTheWay) {
  ObstacleSet obstacles;
  Eigen::Isometry3d wall = Eigen::Isometry3d::Identity();
  wall.translate(Eigen::Vector3d(1.0, 0.0, 0.0));
  obstacles.add(Shape::box(0.02, 2.0, 1.0), wall);
  const RigidBody robot({Shape::box(0.3, 0.3, 0.5)}, 1e-6);
  EXPECT_TRUE(sweptCollide(obstacles, robot, {0, 0, 0}, {2, 0, 0}));  // endpoints are clear
  EXPECT_FALSE(obstacles.collides(robot, {0, 0, 0}));
  EXPECT_FALSE(obstacles.collides(robot, {2, 0, 0}));
  EXPECT_FALSE(sweptCollide(obstacles, robot, {0, 0, 0}, {0, 0.8, 0}));
  // Touching the wall counts (the body is grown by the tolerance).
  EXPECT_TRUE(sweptCollide(obstacles, robot, {0, 0, 0}, {0.84, 0, 0}));
}

}  // namespace
}  // namespace mrmp
