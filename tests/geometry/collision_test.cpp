#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "mrmp/geometry/obstacle_set.hpp"
#include "mrmp/geometry/pose2.hpp"
#include "mrmp/geometry/rigid_body.hpp"
#include "mrmp/geometry/shape.hpp"
#include "mrmp/geometry/swept.hpp"

namespace {

using mrmp::Pose2;
using mrmp::RigidBody;
using mrmp::Shape;

Eigen::Isometry3d at(double x, double y, double z = 0.0) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(x, y, z));
  return t;
}

RigidBody unitBox(double offset = 0.0) { return RigidBody({Shape::box(1, 1, 1)}, offset); }

TEST(RigidBodyTest, RejectsEmptyAndVanishingBodies) {
  EXPECT_THROW(RigidBody(std::vector<Shape>{}), std::invalid_argument);
  EXPECT_THROW(RigidBody({Shape::box(1, 1, 1)}, -0.5), std::invalid_argument);
  EXPECT_THROW(Shape::box(0, 1, 1), std::invalid_argument);
}

TEST(RigidBodyTest, PlanarRadiusIncludesOriginsAndOffset) {
  const RigidBody body({Shape::box(1, 1, 1), Shape::sphere(0.5, at(2, 0))});
  EXPECT_NEAR(body.planarRadius(), 2.5, 1e-12);
  const RigidBody grown({Shape::sphere(1)}, 0.1);
  EXPECT_GE(grown.planarRadius(), 1.1);
}

TEST(CollideTest, SeparatedOverlappingAndRotated) {
  const RigidBody a = unitBox();
  const RigidBody b = unitBox();
  EXPECT_FALSE(mrmp::collide(a, Pose2{0, 0, 0}, b, Pose2{1.5, 0, 0}));
  EXPECT_TRUE(mrmp::collide(a, Pose2{0, 0, 0}, b, Pose2{0.9, 0.2, 0}));
  // Turned by 45 degrees, b reaches sqrt(2)/2 from its centre along x.
  EXPECT_TRUE(mrmp::collide(a, Pose2{0, 0, 0}, b, Pose2{1.2, 0, M_PI / 4}));
  EXPECT_FALSE(mrmp::collide(a, Pose2{0, 0, 0}, b, Pose2{1.25, 0, M_PI / 4}));
}

TEST(CollideTest, ShapeOriginsAreInTheBodyFrame) {
  const RigidBody offset_box({Shape::box(1, 1, 1, at(3, 0))});
  const RigidBody b = unitBox();
  EXPECT_TRUE(mrmp::collide(offset_box, Pose2{0, 0, 0}, b, Pose2{3, 0, 0}));
  EXPECT_FALSE(mrmp::collide(offset_box, Pose2{0, 0, 0}, b, Pose2{0, 0, 0}));
  // Turning the body by 90 degrees swings the shape to (0, 3).
  EXPECT_TRUE(mrmp::collide(offset_box, Pose2{0, 0, M_PI / 2}, b, Pose2{0, 3, 0}));
}

TEST(CollideTest, OffsetsDecideTouchingBoxes) {
  // Unit boxes centred 1 apart share the face x = 0.5.
  const Pose2 pa{0, 0, 0};
  const Pose2 pb{1, 0, 0};
  EXPECT_TRUE(mrmp::collide(unitBox(1e-6), pa, unitBox(), pb));
  EXPECT_TRUE(mrmp::collide(unitBox(1e-6), pa, unitBox(1e-6), pb));
  EXPECT_FALSE(mrmp::collide(unitBox(-1e-6), pa, unitBox(), pb));
  EXPECT_FALSE(mrmp::collide(unitBox(-1e-6), pa, unitBox(-1e-6), pb));
}

TEST(DistanceTest, MatchesTheGap) {
  const RigidBody a = unitBox();
  const RigidBody b({Shape::sphere(0.5)});
  EXPECT_NEAR(mrmp::distance(a, Pose2{0, 0, 0}, a, Pose2{3, 0, 0}), 2.0, 1e-6);
  EXPECT_NEAR(mrmp::distance(a, Pose2{0, 0, 0}, b, Pose2{0, 2, 0}), 1.0, 1e-6);
  EXPECT_EQ(mrmp::distance(a, Pose2{0, 0, 0}, b, Pose2{0.5, 0.5, 0}), 0.0);
  // Offsets change the distance by their sum.
  EXPECT_NEAR(mrmp::distance(unitBox(0.1), Pose2{0, 0, 0}, unitBox(-0.1), Pose2{3, 0, 0}), 2.0,
              1e-6);
  EXPECT_NEAR(mrmp::distance(unitBox(0.1), Pose2{0, 0, 0}, unitBox(), Pose2{3, 0, 0}), 1.9, 1e-6);
}

TEST(ObstacleSetTest, EmptySetIsFree) {
  const mrmp::ObstacleSet set;
  EXPECT_EQ(set.size(), 0u);
  EXPECT_FALSE(set.collides(unitBox(), Pose2{0, 0, 0}));
  EXPECT_EQ(set.distance(unitBox(), Pose2{0, 0, 0}), std::numeric_limits<double>::infinity());
}

TEST(ObstacleSetTest, CollidesAndMeasuresDistance) {
  mrmp::ObstacleSet set;
  set.add(Shape::box(1, 1, 1), at(5, 0));
  set.add(Shape::box(1, 1, 1, at(0, 2)), at(5, 0));  // origin composed with the pose: (5, 2)
  set.add(Shape::sphere(0.5), at(-5, 0));
  EXPECT_EQ(set.size(), 3u);
  const RigidBody robot({Shape::sphere(0.25)});
  EXPECT_FALSE(robot.shapes().empty());
  EXPECT_TRUE(set.collides(robot, Pose2{5.6, 0, 0}));
  EXPECT_TRUE(set.collides(robot, Pose2{5, 2.6, 0}));
  EXPECT_TRUE(set.collides(robot, Pose2{-4.3, 0, 0}));
  EXPECT_FALSE(set.collides(robot, Pose2{0, 0, 0}));
  EXPECT_FALSE(set.collides(robot, Pose2{5, 1, 0}));  // between the two boxes
  EXPECT_NEAR(set.distance(robot, Pose2{0, 0, 0}), 4.25, 1e-6);
  EXPECT_NEAR(set.distance(robot, Pose2{5, 1, 0}), 0.25, 1e-6);
  EXPECT_EQ(set.distance(robot, Pose2{5, 0, 0}), 0.0);
}

TEST(ObstacleSetTest, TouchingObstaclesDependOnTheOffset) {
  mrmp::ObstacleSet set;
  set.add(Shape::box(1, 1, 1), at(1, 0));
  EXPECT_TRUE(set.collides(unitBox(1e-6), Pose2{0, 0, 0}));
  EXPECT_FALSE(set.collides(unitBox(-1e-6), Pose2{0, 0, 0}));
}

TEST(ObstacleSetTest, MeshObstacles) {
  auto mesh = std::make_shared<mrmp::TriangleMesh>();
  // A closed tetrahedron with a corner at the origin.
  mesh->vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  mesh->triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  mrmp::ObstacleSet set;
  set.add(Shape::meshShape(mesh, Eigen::Vector3d::Constant(2)), at(10, 0, -0.5));
  const RigidBody robot({Shape::box(0.2, 0.2, 1)});
  EXPECT_TRUE(set.collides(robot, Pose2{10.5, 0.5, 0}));
  EXPECT_FALSE(set.collides(robot, Pose2{9.5, 0.5, 0}));
  EXPECT_NEAR(set.distance(robot, Pose2{9.5, 0.5, 0}), 0.4, 1e-6);
}

// Two thin boxes (0.02 thick along x) swap places head-on within one step: they overlap only
// while |4 s - 2| < 0.02, a window of 1% of the step around s = 0.5.
class ThinBoxesTest : public ::testing::Test {
 protected:
  const RigidBody a{{Shape::box(0.02, 1, 1)}};
  const RigidBody b{{Shape::box(0.02, 1, 1)}};
  const Pose2 a0{-1, 0, 0};
  const Pose2 a1{1, 0, 0};
  const Pose2 b0{1, 0, 0};
  const Pose2 b1{-1, 0, 0};
};

TEST_F(ThinBoxesTest, TenEvenlySpacedInstantsMissTheCollision) {
  constexpr int kSamples = 10;
  for (int k = 0; k < kSamples; ++k) {
    const double s = static_cast<double>(k) / (kSamples - 1);
    EXPECT_FALSE(mrmp::collide(a, mrmp::interpolate(a0, a1, s), b, mrmp::interpolate(b0, b1, s)))
        << "s = " << s;
  }
  // Yet they do collide in between.
  EXPECT_TRUE(mrmp::collide(a, mrmp::interpolate(a0, a1, 0.5), b, mrmp::interpolate(b0, b1, 0.5)));
}

TEST_F(ThinBoxesTest, SweptCheckCatchesTheCollision) {
  EXPECT_TRUE(mrmp::sweptCollide(a, a0, a1, b, b0, b1));
}

TEST_F(ThinBoxesTest, SweptCheckPassesBoxesThatMissEachOther) {
  const Pose2 side0{1, 1.5, 0};
  const Pose2 side1{-1, 1.5, 0};
  EXPECT_FALSE(mrmp::sweptCollide(a, a0, a1, b, side0, side1));
  // Following each other at the same speed they never meet either.
  EXPECT_FALSE(mrmp::sweptCollide(a, a0, a1, b, Pose2{-0.5, 0, 0}, Pose2{1.5, 0, 0}));
}

TEST_F(ThinBoxesTest, SweptCheckAgainstAThinObstacle) {
  mrmp::ObstacleSet set;
  set.add(Shape::box(0.02, 1, 1));
  EXPECT_TRUE(mrmp::sweptCollide(set, a, a0, a1));
  EXPECT_FALSE(mrmp::sweptCollide(set, a, Pose2{-1, 2, 0}, Pose2{1, 2, 0}));
}

}  // namespace
