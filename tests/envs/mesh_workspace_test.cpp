#include "mrmp/envs/mesh_workspace.hpp"

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "mrmp/envs/robot_body.hpp"
#include "mrmp/error.hpp"

namespace {

using mrmp::Pose2;

const std::string kWarehouse =
    (std::filesystem::path(MRMP_SOURCE_DIR) / "envs" / "data" / "warehouse.obj").string();

Eigen::Isometry3d at(double x, double y) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(x, y, 0));
  return t;
}

TEST(MeshWorkspaceTest, WarehouseWithWalls) {
  const mrmp::Workspace ws = mrmp::meshWorkspace({{kWarehouse}}, {0, 0, 10, 10});
  ASSERT_TRUE(ws.obstacles);
  EXPECT_EQ(ws.obstacles->size(), 5u);  // the mesh and four walls
  EXPECT_EQ(ws.min_x, 0.0);
  EXPECT_EQ(ws.min_y, 0.0);
  EXPECT_EQ(ws.max_x, 10.0);
  EXPECT_EQ(ws.max_y, 10.0);

  const mrmp::RobotBody robot = mrmp::RobotBody::square();  // 0.5 x 0.5 x 1
  const auto& body = robot.obstacleBody();
  EXPECT_TRUE(ws.obstacles->collides(body, Pose2{5, 2.3, 0}));     // shelf_a
  EXPECT_TRUE(ws.obstacles->collides(body, Pose2{1.0, 3.65, 0}));  // the western pillar
  EXPECT_FALSE(ws.obstacles->collides(body, Pose2{5, 3.65, 0}));   // the aisle
  EXPECT_NEAR(ws.obstacles->distance(body, Pose2{5, 3.65, 0}), 0.8, 1e-5);
  // The walls: inside, touching a bound, across it and far outside.
  EXPECT_FALSE(ws.obstacles->collides(body, Pose2{0.5, 1, 0}));
  EXPECT_TRUE(ws.obstacles->collides(body, Pose2{0.25, 1, 0}));
  EXPECT_FALSE(ws.obstacles->collides(robot.robotBody(), Pose2{0.25, 1, 0}));
  EXPECT_TRUE(ws.obstacles->collides(body, Pose2{5, 10.1, 0}));
  EXPECT_TRUE(ws.obstacles->collides(body, Pose2{10.3, 10.3, 0}));  // a corner
}

TEST(MeshWorkspaceTest, WithoutWallsAndWithPosesAndScales) {
  mrmp::MeshObstacle moved{kWarehouse, at(20, 0)};
  mrmp::MeshObstacle scaled{kWarehouse, at(0, 20), Eigen::Vector3d(2, 1, 1)};
  mrmp::WorkspaceBounds bounds{-10, -10, 50, 50};
  bounds.walls = false;
  const mrmp::Workspace ws = mrmp::meshWorkspace({moved, scaled}, bounds);
  EXPECT_EQ(ws.obstacles->size(), 2u);
  const mrmp::RobotBody robot = mrmp::RobotBody::square();
  EXPECT_TRUE(ws.obstacles->collides(robot.obstacleBody(), Pose2{25, 2.3, 0}));
  EXPECT_FALSE(ws.obstacles->collides(robot.obstacleBody(), Pose2{5, 2.3, 0}));
  EXPECT_TRUE(ws.obstacles->collides(robot.obstacleBody(), Pose2{15, 22.3, 0}));  // x scaled
  EXPECT_FALSE(ws.obstacles->collides(robot.obstacleBody(), Pose2{-5, 5, 0}));    // no walls
}

TEST(MeshWorkspaceTest, BoxWorkspace) {
  const mrmp::Workspace ws =
      mrmp::boxWorkspace({{Eigen::Vector3d(1, 2, 1), at(5, 5)}}, {0, 0, 10, 8});
  EXPECT_EQ(ws.obstacles->size(), 5u);
  EXPECT_EQ(ws.max_y, 8.0);
  const mrmp::RobotBody robot = mrmp::RobotBody::square();
  EXPECT_TRUE(ws.obstacles->collides(robot.obstacleBody(), Pose2{5, 6.1, 0}));
  EXPECT_FALSE(ws.obstacles->collides(robot.obstacleBody(), Pose2{5, 6.3, 0}));
  EXPECT_TRUE(ws.obstacles->collides(robot.obstacleBody(), Pose2{9.9, 4, 0}));
  EXPECT_NEAR(ws.obstacles->distance(robot.obstacleBody(), Pose2{7, 5, 0}), 1.25, 1e-5);
}

TEST(MeshWorkspaceTest, BadInput) {
  using mrmp::InputError;
  EXPECT_THROW(mrmp::boxWorkspace({}, {0, 0, 0, 10}), InputError);
  EXPECT_THROW(mrmp::boxWorkspace({}, {0, 5, 10, 1}), InputError);
  EXPECT_THROW(mrmp::meshWorkspace({}, {0, 0, std::nan(""), 10}), InputError);
  mrmp::WorkspaceBounds thin{0, 0, 10, 10};
  thin.wall_thickness = 0;
  EXPECT_THROW(mrmp::boxWorkspace({}, thin), InputError);
  thin.walls = false;
  EXPECT_NO_THROW(mrmp::boxWorkspace({}, thin));
  EXPECT_THROW(mrmp::boxWorkspace({{Eigen::Vector3d(1, 0, 1), at(1, 1)}}, {0, 0, 10, 10}),
               InputError);
  EXPECT_THROW(
      mrmp::meshWorkspace({{kWarehouse, at(0, 0), Eigen::Vector3d(1, 0, 1)}}, {0, 0, 10, 10}),
      InputError);
  EXPECT_THROW(mrmp::meshWorkspace({{"no/such/mesh.obj"}}, {0, 0, 10, 10}), mrmp::ParseError);
}

}  // namespace
