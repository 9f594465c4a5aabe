// Robot outlines and convex hulls.

#include "mrmp/viz/footprint.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "mrmp/robots/urdf_robot.hpp"
#include "mrmp/viz/convex_hull.hpp"
#include "test_support.hpp"

namespace mrmp::viz {
namespace {

std::filesystem::path model(const std::string& name) {
  return std::filesystem::path(MRMP_SOURCE_DIR) / "robots" / "models" / name;
}

TEST(ConvexHull, DropsInnerAndCollinearPointsCounterClockwise) {
  const auto hull =
      convexHull({{0, 0}, {2, 0}, {1, 0}, {2, 2}, {0, 2}, {1, 1}, {0, 1}, {2, 2}, {0, 0}});
  ASSERT_EQ(hull.size(), 4u);
  EXPECT_DOUBLE_EQ(signedArea(hull), 4.0);
  EXPECT_LT(convexHull({{0, 0}, {1, 1}, {2, 2}}).size(), 3u);
}

TEST(Footprint, TheStudysSquare) {
  const Footprint f = footprintOf(RobotBody::square(0.5), Frame{});
  ASSERT_EQ(f.outline.size(), 4u);
  for (const Point& p : f.outline) {
    EXPECT_DOUBLE_EQ(std::abs(p.x), 0.25);
    EXPECT_DOUBLE_EQ(std::abs(p.y), 0.25);
  }
  EXPECT_DOUBLE_EQ(f.radius, std::hypot(0.25, 0.25));
}

TEST(Footprint, ACarIsItsBodySeenFromAbove) {
  const RobotModel car = loadUrdf(model("car.urdf").string());
  const RobotBody body("car", car.shapes, ConfigSpace::SE2);
  const Footprint f = footprintOf(body, Frame{});
  // The 0.8 x 0.4 body contains the cabin's outline.
  ASSERT_EQ(f.outline.size(), 4u);
  for (const Point& p : f.outline) {
    EXPECT_NEAR(std::abs(p.x), 0.4, 1e-12);
    EXPECT_NEAR(std::abs(p.y), 0.2, 1e-12);
  }
  EXPECT_EQ(f.name, "car");
}

TEST(Footprint, ADiscContainsItsCircleAndFlipsWithTheFrame) {
  const RobotModel disc = loadUrdf(model("disc.urdf").string());
  const RobotBody body("disc", disc.shapes, ConfigSpace::R2);
  const Footprint up = footprintOf(body, Frame{0, 0, 1, 1, true});
  const Footprint down = footprintOf(body, Frame{0, 0, 1, 1, false});
  ASSERT_GE(up.outline.size(), 48u);
  const double r = 0.25;  // the URDF's cylinder radius
  for (const Point& p : up.outline) {
    EXPECT_GE(std::hypot(p.x, p.y), r - 1e-12);
    EXPECT_LE(std::hypot(p.x, p.y), r * 1.01);
  }
  ASSERT_EQ(up.outline.size(), down.outline.size());
  for (std::size_t i = 0; i < up.outline.size(); ++i) {
    EXPECT_DOUBLE_EQ(up.outline[i].y, -down.outline[i].y);
  }
}

TEST(Footprint, AMeshRobotIsTheHullOfItsVertices) {
  const RobotModel wedge = loadUrdf(model("mesh_robot.urdf").string());
  const RobotBody body("wedge", wedge.shapes, ConfigSpace::SE2);
  const Footprint f = footprintOf(body, Frame{});
  EXPECT_GE(f.outline.size(), 3u);
  EXPECT_GT(std::abs(signedArea(f.outline)), 0.0);
  EXPECT_NEAR(f.radius, body.radius(), body.radius() * 0.05);
}

}  // namespace
}  // namespace mrmp::viz
