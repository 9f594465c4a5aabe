#include "mrmp/roadmaps/hybrid_grid_roadmap.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "mrmp/envs/movingai.hpp"
#include "mrmp/envs/robot_body.hpp"
#include "mrmp/envs/workspace.hpp"
#include "mrmp/error.hpp"
#include "test_support.hpp"

namespace mrmp {
namespace {

GridMap parseRows(const std::vector<std::string>& rows) {
  GridMap m(int(rows[0].size()), int(rows.size()));
  for (int y = 0; y < m.height(); ++y) {
    for (int x = 0; x < m.width(); ++x) m.setBlocked(x, y, rows[y][x] == '@');
  }
  return m;
}

HybridGridRoadmap build(const GridMap& m, int r) {
  HybridGridParams p;
  p.resolution = r;
  return buildHybridGridRoadmap(m, p);
}

HybridGridRoadmap buildFcl(const GridMap& m, int r, double side = 0.5) {
  HybridGridParams p;
  p.resolution = r;
  p.footprint = side;
  const Workspace ws = gridWorkspace(m);
  const RobotBody robot = RobotBody::square(side);
  return buildHybridGridRoadmap(m, p, [&](double x, double y) {
    return !ws.obstacles->collides(robot.obstacleBody(), Pose2{x, y, 0.0});
  });
}

void expectSameRoadmap(const Roadmap& a, const Roadmap& b) {
  ASSERT_EQ(a.numVertices(), b.numVertices());
  ASSERT_EQ(a.numEdges(), b.numEdges());
  for (VertexId v = 0; v < a.numVertices(); ++v) {
    ASSERT_EQ(a.latticeX(v), b.latticeX(v));
    ASSERT_EQ(a.latticeY(v), b.latticeY(v));
    ASSERT_EQ(a.degree(v), b.degree(v));
  }
  for (EdgeId e = 0; e < a.numEdges(); ++e) ASSERT_EQ(a.target(e), b.target(e));
}

TEST(HybridGridRoadmap, EmptyMapHasFullLattice) {
  const GridMap m(8, 8);
  for (int r : {1, 2, 4, 8}) {
    const auto g = build(m, r);
    const std::size_t side = 7 * r + 1;
    EXPECT_EQ(g.roadmap->numVertices(), side * side) << "r=" << r;
    EXPECT_EQ(g.roadmap->numEdges(), 2 * 2 * side * (side - 1)) << "r=" << r;
    EXPECT_EQ(g.lattice_points, side * side);
    EXPECT_TRUE(g.roadmap->unitDurations());
  }
}

TEST(HybridGridRoadmap, ResolutionOneIsTheGrid) {
  // Free cells become vertices, 4-neighbour free pairs become edges, isolated cells vanish.
  const GridMap m = parseRows({"..@.", "@.@@", "...@", "@@@."});
  const auto g = build(m, 1);
  EXPECT_EQ(g.roadmap->numVertices(), 6u);  // the lone cells at (3, 0) and (3, 3) are dropped
  EXPECT_EQ(g.cellVertex(3, 0), kNoVertex);
  EXPECT_EQ(g.cellVertex(3, 3), kNoVertex);
  EXPECT_NE(g.cellVertex(1, 1), kNoVertex);
  EXPECT_EQ(g.roadmap->numEdges() / 2, 5u);
}

TEST(HybridGridRoadmap, FootprintMustNotTouchObstacles) {
  // One blocked cell in the middle of a 3x3 map, r = 2: lattice points at x or y = 1.0 or 2.0
  // touch the blocked cell [1,2]^2 and are removed; so are edges whose midpoint footprints touch.
  const GridMap m = parseRows({"...", ".@.", "..."});
  const auto g = build(m, 2);
  // 5x5 lattice; the inner 3x3 points (1..3, 1..3) touch the obstacle.
  EXPECT_EQ(g.roadmap->numVertices(), 25u - 9u);
  EXPECT_EQ(g.roadmap->latticeVertex(1, 1), kNoVertex);
  EXPECT_NE(g.roadmap->latticeVertex(0, 1), kNoVertex);
  // The edge (0,0)-(1,0) has midpoint x = 0.75, footprint [0.5, 1.0] x [0.25, 0.75]: clear.
  const VertexId a = g.roadmap->latticeVertex(0, 0), b = g.roadmap->latticeVertex(1, 0);
  EXPECT_NE(g.roadmap->findEdge(a, b), kNoEdge);
  // r = 4: the point at x = 0.75 (ix = 1) touches the obstacle's corner diagonally at (1, 1)?
  // Its footprint is [0.5, 1.0] x [0.5, 1.0], which touches cell (1, 1) at the corner.
  const auto g4 = build(m, 4);
  EXPECT_EQ(g4.roadmap->latticeVertex(1, 1), kNoVertex);
  EXPECT_NE(g4.roadmap->latticeVertex(1, 0), kNoVertex);
}

TEST(HybridGridRoadmap, CellVertexIsTheCellCentre) {
  const GridMap m(5, 4);
  const auto g = build(m, 4);
  const VertexId v = g.cellVertex(3, 2);
  ASSERT_NE(v, kNoVertex);
  EXPECT_DOUBLE_EQ(g.roadmap->config(v)[0], 3.5);
  EXPECT_DOUBLE_EQ(g.roadmap->config(v)[1], 2.5);
}

TEST(HybridGridRoadmap, BadParametersAreErrors) {
  const GridMap m(4, 4);
  HybridGridParams p;
  p.resolution = 0;
  EXPECT_THROW(buildHybridGridRoadmap(m, p), InputError);
  p.resolution = 1;
  p.footprint = 0.12345;
  EXPECT_THROW(buildHybridGridRoadmap(m, p), InputError);
}

// The size is predicted from the map and the resolution and checked before anything is built.
TEST(HybridGridRoadmap, SizesOverTheBudgetAreErrorsBeforeBuilding) {
  const GridMap open(256, 256);
  EXPECT_EQ(estimateHybridGridVertices(open, 64), 268435456u);
  HybridGridParams p;
  p.resolution = 64;
  try {
    buildHybridGridRoadmap(open, p);
    ADD_FAILURE() << "no error";
  } catch (const BudgetError& e) {
    EXPECT_STREQ(e.what(),
                 "resolution 64 gives about 268,435,456 roadmap vertices, over the budget of "
                 "20,000,000");
  }
  // passable * r^2 does not fit in 64 bits: saturated, not wrapped to a small count.
  p.resolution = std::numeric_limits<int>::max();
  EXPECT_EQ(estimateHybridGridVertices(open, p.resolution),
            std::numeric_limits<std::uint64_t>::max());
  try {
    buildHybridGridRoadmap(GridMap(4, 4), p);
    ADD_FAILURE() << "no error";
  } catch (const BudgetError& e) {
    EXPECT_NE(std::string(e.what()).find("gives more than 18,446,744,073,709,551,614"),
              std::string::npos)
        << e.what();
  }
  // Within a budget, the build goes ahead (r = 65 was refused outright before).
  p.resolution = 65;
  p.budget = BuildBudget::forVertices(16 * 65 * 65);
  EXPECT_EQ(buildHybridGridRoadmap(GridMap(4, 4), p).roadmap->numVertices(), 196u * 196u);
  p.budget = BuildBudget::forVertices(16 * 65 * 65 - 1);
  EXPECT_THROW(buildHybridGridRoadmap(GridMap(4, 4), p), BudgetError);
  // A mostly blocked map: few vertices, but the build visits every lattice point.
  GridMap walled(100, 100);
  for (int y = 0; y < 100; ++y) {
    for (int x = 0; x < 100; ++x) walled.setBlocked(x, y, x > 1 || y > 1);
  }
  p.resolution = 4;
  p.budget = BuildBudget::forVertices(1000);
  try {
    buildHybridGridRoadmap(walled, p);
    ADD_FAILURE() << "no error";
  } catch (const BudgetError& e) {
    EXPECT_STREQ(e.what(),
                 "resolution 4 visits about 157,609 lattice points, over the budget of 10,000 "
                 "lattice points (10 per vertex of the budget)");
  }
}

TEST(HybridGridRoadmap, ExactPathEqualsFclOnHandMadeMaps) {
  const std::vector<std::vector<std::string>> maps = {
      {"..@.", "@.@@", "...@", "@@@."},
      {"...", ".@.", "..."},
      {".....@....", "..@@.@.@..", ".....@....", "@@.@@@..@.", "..........", ".@..@@@.@."},
  };
  for (const auto& rows : maps) {
    const GridMap m = parseRows(rows);
    for (int r : {1, 2, 3, 4, 5, 8}) {
      SCOPED_TRACE("r=" + std::to_string(r));
      expectSameRoadmap(*build(m, r).roadmap, *buildFcl(m, r).roadmap);
    }
  }
}

TEST(HybridGridRoadmap, ExactPathEqualsFclForOtherFootprints) {
  const GridMap m =
      parseRows({".....@....", "..@@.@.@..", ".....@....", "@@.@@@..@.", ".........."});
  for (double side : {0.25, 0.4, 0.75, 1.0}) {
    for (int r : {1, 2, 4}) {
      SCOPED_TRACE("side=" + std::to_string(side) + " r=" + std::to_string(r));
      HybridGridParams p;
      p.resolution = r;
      p.footprint = side;
      expectSameRoadmap(*buildHybridGridRoadmap(m, p).roadmap, *buildFcl(m, r, side).roadmap);
    }
  }
}

// The study's Table II: vertex counts for its 27 maps at r = 1, 2, 4.
TEST(HybridGridRoadmap, VertexCountsMatchTheStudysTable) {
  MRMP_REQUIRE_MOVINGAI(movingai);
  MRMP_REQUIRE_REFERENCE(reference);
  std::ifstream in(reference / "paper-table2.csv");
  ASSERT_TRUE(in) << "cannot read paper-table2.csv";
  std::string line;
  std::getline(in, line);
  ASSERT_EQ(line.rfind("map,resolution,states", 0), 0u) << line;
  std::map<std::string, GridMap> maps;
  int checked = 0;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string name, rs, states;
    std::getline(ss, name, ',');
    std::getline(ss, rs, ',');
    std::getline(ss, states, ',');
    auto it = maps.find(name);
    if (it == maps.end()) {
      it =
          maps.emplace(name, loadMovingAiMap((movingai / "maps" / (name + ".map")).string())).first;
    }
    const auto g = build(it->second, std::stoi(rs));
    EXPECT_EQ(g.roadmap->numVertices(), std::stoull(states)) << name << " r=" << rs;
    ++checked;
  }
  EXPECT_EQ(checked, 81);
}

// The FCL path agrees with the exact one on real maps too (small ones, to keep the test fast).
TEST(HybridGridRoadmap, ExactPathEqualsFclOnStudyMaps) {
  MRMP_REQUIRE_MOVINGAI(movingai);
  for (const char* name : {"random-32-32-20", "room-32-32-4", "maze-32-32-2"}) {
    const GridMap m = loadMovingAiMap((movingai / "maps" / (std::string(name) + ".map")).string());
    for (int r : {1, 2, 4}) {
      SCOPED_TRACE(std::string(name) + " r=" + std::to_string(r));
      expectSameRoadmap(*build(m, r).roadmap, *buildFcl(m, r).roadmap);
    }
  }
}

}  // namespace
}  // namespace mrmp
