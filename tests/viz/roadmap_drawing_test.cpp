// Roadmaps as line drawings.

#include "mrmp/viz/roadmap_drawing.hpp"

#include <gtest/gtest.h>

#include "mrmp/envs/movingai.hpp"
#include "mrmp/roadmaps/hybrid_grid_roadmap.hpp"
#include "test_support.hpp"

namespace mrmp::viz {
namespace {

TEST(DrawRoadmap, MergesTheRowsAndColumnsOfALattice) {
  const GridMap map = loadMovingAiMap((testing::dataDir() / "open-4x4.map").string());
  HybridGridParams params;
  params.resolution = 2;
  const HybridGridRoadmap grid = buildHybridGridRoadmap(map, params);
  const RoadmapDrawing d = drawRoadmap(*grid.roadmap, Frame{0, 0, 4, 4, false}, "square");
  EXPECT_EQ(d.vertices.size(), 49u);
  EXPECT_EQ(d.edges, 84u);
  EXPECT_EQ(d.segment_ends.size(), 2u * 14u);  // 7 rows and 7 columns, one segment each
  EXPECT_DOUBLE_EQ(d.spacing, 0.5);
  EXPECT_EQ(d.label, "square");
}

TEST(DrawRoadmap, KeepsGapsAndDiagonals) {
  RoadmapBuilder b(ConfigSpace::R2);
  const double c[][2] = {{0, 0}, {1, 0}, {3, 0}, {4, 0}, {4, 1}};
  for (const auto& p : c) b.addVertex(p);
  b.addEdge(0, 1);
  b.addEdge(2, 3);
  b.addEdge(1, 4, 3);  // a diagonal
  const Roadmap r = std::move(b).build();
  const RoadmapDrawing d = drawRoadmap(r, Frame{0, 0, 4, 1, true});
  EXPECT_EQ(d.edges, 3u);
  ASSERT_EQ(d.segment_ends.size(), 6u);    // [0, 1] and [3, 4] stay apart
  EXPECT_DOUBLE_EQ(d.vertices[4].y, 0.0);  // y up: world y 1 is the top of the picture
}

}  // namespace
}  // namespace mrmp::viz
