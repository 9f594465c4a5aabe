// Obstacles as plane figures: grid cells merged into rectangles, meshes projected.

#include "mrmp/viz/obstacles.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "mrmp/envs/movingai.hpp"
#include "mrmp/geometry/mesh_loader.hpp"
#include "test_support.hpp"

namespace mrmp::viz {
namespace {

bool insideRect(const std::vector<Rect>& rects, double x, double y) {
  for (const Rect& r : rects) {
    if (x > r.x && x < r.x + r.w && y > r.y && y < r.y + r.h) return true;
  }
  return false;
}

TEST(GridObstacles, CoverExactlyTheBlockedCells) {
  const GridMap map = loadMovingAiMap((testing::dataDir() / "blocked.map").string());
  const Frame frame{0, 0, double(map.width()), double(map.height()), false};
  const Obstacles o = gridObstacles(map, frame);
  double area = 0;
  for (const Rect& r : o.rects) area += r.w * r.h;
  std::size_t blocked = 0;
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      blocked += map.blocked(x, y);
      EXPECT_EQ(insideRect(o.rects, x + 0.5, y + 0.5), map.blocked(x, y)) << x << "," << y;
    }
  }
  EXPECT_DOUBLE_EQ(area, double(blocked));  // no overlaps
  EXPECT_TRUE(o.polygons.empty());
}

TEST(GridObstacles, MergeRunsAcrossRows) {
  GridMap map(6, 5);
  for (int y = 1; y <= 3; ++y) {
    for (int x = 1; x <= 3; ++x) map.setBlocked(x, y);
  }
  map.setBlocked(5, 0);
  const Obstacles o = gridObstacles(map, Frame{0, 0, 6, 5, false});
  ASSERT_EQ(o.rects.size(), 2u);
  bool square = false;
  for (const Rect& r : o.rects) {
    if (r.w == 3 && r.h == 3) square = r.x == 1 && r.y == 1;
  }
  EXPECT_TRUE(square);
}

TEST(GridObstacles, FlipWithAnUpwardFrame) {
  GridMap map(2, 2);
  map.setBlocked(0, 0);
  const Obstacles o = gridObstacles(map, Frame{0, 0, 2, 2, true});
  ASSERT_EQ(o.rects.size(), 1u);
  EXPECT_DOUBLE_EQ(o.rects[0].x, 0);
  EXPECT_DOUBLE_EQ(o.rects[0].y, 1);  // world y in [0, 1] is the lower half of the picture
}

// Meshes are read as 32-bit floats (assimp): coordinates compare to 1e-6.
TEST(MeshObstacles, ABoxIsItsRectangle) {
  PlacedMesh wall{loadMesh((testing::dataDir() / "wall.obj").string())};
  const Obstacles o = meshObstacles({wall}, Frame{0, 0, 6, 3, true});
  ASSERT_EQ(o.polygons.size(), 1u);
  ASSERT_EQ(o.polygons[0].size(), 4u);
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  for (const Point& p : o.polygons[0]) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  EXPECT_NEAR(x0, 2.8, 1e-6);
  EXPECT_NEAR(x1, 3.2, 1e-6);
  EXPECT_NEAR(y0, 3 - 1.2, 1e-6);  // y up: world y 1.2 is picture y 1.8
  EXPECT_NEAR(y1, 3, 1e-6);
}

TEST(MeshObstacles, PoseAndScaleApply) {
  PlacedMesh wall{loadMesh((testing::dataDir() / "wall.obj").string())};
  wall.scale = Eigen::Vector3d(2, 1, 1);
  wall.pose.translate(Eigen::Vector3d(1, 0, 0));
  const Obstacles o = meshObstacles({wall}, Frame{0, 0, 10, 3, false});
  ASSERT_EQ(o.polygons.size(), 1u);
  double x0 = 1e9, x1 = -1e9;
  for (const Point& p : o.polygons[0]) x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
  EXPECT_NEAR(x0, 2 * 2.8 + 1, 1e-6);
  EXPECT_NEAR(x1, 2 * 3.2 + 1, 1e-6);
}

TEST(MeshObstacles, ANonConvexPartKeepsItsTriangles) {
  // An L of three unit squares in the plane z = 0 (one connected part): its hull would cover the
  // missing corner, so its triangles are drawn.
  auto mesh = std::make_shared<TriangleMesh>();
  for (int y = 0; y <= 2; ++y) {
    for (int x = 0; x <= 2; ++x) mesh->vertices.emplace_back(x, y, 0);
  }
  auto id = [](int x, int y) { return y * 3 + x; };
  for (auto [x, y] : {std::pair{0, 0}, {1, 0}, {0, 1}}) {
    mesh->triangles.push_back({id(x, y), id(x + 1, y), id(x + 1, y + 1)});
    mesh->triangles.push_back({id(x, y), id(x + 1, y + 1), id(x, y + 1)});
  }
  const Obstacles o = meshObstacles({PlacedMesh{mesh}}, Frame{0, 0, 2, 2, false});
  EXPECT_EQ(o.polygons.size(), 6u);
  for (const auto& t : o.polygons) EXPECT_EQ(t.size(), 3u);
}

TEST(WorkspaceDrawing, TheMeshesOfAProblemFileAreDrawnYUp) {
  const auto dir = std::filesystem::temp_directory_path() / "mrmp_viz_obstacles_test";
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(testing::dataDir() / "wall.obj", dir / "wall.obj",
                             std::filesystem::copy_options::overwrite_existing);
  const auto disc = std::filesystem::path(MRMP_SOURCE_DIR) / "robots" / "models" / "disc.urdf";
  std::ofstream(dir / "p.yaml")
      << "workspace:\n  meshes:\n    - {file: wall.obj, pose: [1, 0, 0, 0]}\n"
      << "  bounds: [0, 0, 6, 3]\nrobots:\n  - {name: d, urdf: " << disc.string()
      << ", start: [1, 2.5], goal: [5, 2.5]}\nrotation: false\n"
      << "roadmap: {kind: prm, vertices: 10, k: 9, seed: 1}\n";
  const Problem problem = loadProblemFile((dir / "p.yaml").string());
  const WorkspaceDrawing d = workspaceDrawing(*problem.setting);
  EXPECT_TRUE(d.frame.y_up);
  EXPECT_DOUBLE_EQ(d.frame.max_x, 6);
  ASSERT_EQ(d.obstacles.polygons.size(), 1u);
  for (const Point& p : d.obstacles.polygons[0]) {
    EXPECT_TRUE(std::abs(p.x - 3.8) < 1e-6 || std::abs(p.x - 4.2) < 1e-6) << p.x;
  }
  std::filesystem::remove_all(dir);
}

TEST(WorkspaceDrawing, AMapKeepsItsRowsDownwards) {
  const auto setting = buildGridSetting(
      loadMovingAiMap((testing::dataDir() / "blocked.map").string()), GridSettings{});
  const WorkspaceDrawing d = workspaceDrawing(*setting);
  EXPECT_FALSE(d.frame.y_up);
  EXPECT_DOUBLE_EQ(d.frame.max_y, 5);
  EXPECT_FALSE(d.obstacles.rects.empty());
}

}  // namespace
}  // namespace mrmp::viz
