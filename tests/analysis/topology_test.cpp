#include "mrmp/analysis/topology.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "mrmp/envs/map_generator.hpp"
#include "mrmp/envs/movingai.hpp"
#include "mrmp/roadmaps/hybrid_grid_roadmap.hpp"
#include "test_support.hpp"

namespace mrmp {
namespace {

TopologyReport analyseMap(const GridMap& map, int r = 1, const TopologyParams& params = {}) {
  HybridGridParams hp;
  hp.resolution = r;
  const auto grid = buildHybridGridRoadmap(map, hp);
  return analyseTopology(*grid.roadmap, params, gridSpace(map, r));
}

GridMap generated(MapKind kind, int side, std::uint64_t seed, int size_param = 0) {
  MapGenParams p;
  p.kind = kind;
  p.width = p.height = side;
  p.seed = seed;
  if (kind == MapKind::Random) p.obstacles_pct = size_param;
  if (kind == MapKind::Room) p.room_size = size_param;
  if (kind == MapKind::Maze) p.corridor_width = size_param;
  return generateMap(p);
}

/// Four open rooms of side `room` in a 2 x 2 layout, walls one cell thick with a `door`-cell gap
/// in each inner wall segment: large open spaces joined by narrow passages.
GridMap fourRooms(int room, int door) {
  const int side = 2 * room + 1;
  GridMap map(side, side);
  for (int i = 0; i < side; ++i) {
    map.setBlocked(room, i);
    map.setBlocked(i, room);
  }
  for (int d = 0; d < door; ++d) {
    map.setBlocked(room, room / 2 + d, false);
    map.setBlocked(room, room + 1 + room / 2 + d, false);
    map.setBlocked(room / 2 + d, room, false);
    map.setBlocked(room + 1 + room / 2 + d, room, false);
  }
  return map;
}

TEST(TopologyClassNames, AreTheStudysClasses) {
  EXPECT_EQ(topologyClassName(TopologyClass::Open), "open");
  EXPECT_EQ(topologyClassName(TopologyClass::Random), "random");
  EXPECT_EQ(topologyClassName(TopologyClass::Narrow), "narrow");
  EXPECT_EQ(topologyClassName(TopologyClass::Mixed), "mixed");
}

TEST(ClassifyTopology, WalksTheFlowchartInOrder) {
  const TopologyParams p;
  TopologyStats s;
  s.high_share = 0.0;
  s.low_regions = 1;
  std::vector<std::string> why;
  EXPECT_EQ(classifyTopology(s, p, &why), TopologyClass::Open);
  ASSERT_EQ(why.size(), 2u);
  EXPECT_NE(why.back().find("open"), std::string::npos);

  s.low_regions = 3;  // outlying low regions: not one smooth hill
  s.bc_cv = 0.8;
  s.roughness = 0.3;
  EXPECT_EQ(classifyTopology(s, p), TopologyClass::Random);
  s.low_regions = 1;
  s.high_share = 0.02;
  EXPECT_EQ(classifyTopology(s, p), TopologyClass::Random);

  s.roughness = 0.1;  // smooth: a tree-like corridor network, not random
  s.largest_low_region_cells = 799;
  EXPECT_EQ(classifyTopology(s, p), TopologyClass::Narrow);
  s.roughness = 0.3;
  s.bc_cv = 1.05;  // the bound belongs to the structured side
  EXPECT_EQ(classifyTopology(s, p), TopologyClass::Narrow);
  s.largest_low_region_cells = 800;
  why.clear();
  EXPECT_EQ(classifyTopology(s, p, &why), TopologyClass::Mixed);
  EXPECT_EQ(why.size(), 5u);
  EXPECT_NE(why.back().find("mixed"), std::string::npos);

  TopologyParams q;
  q.large_open_space_cells = 2000;
  EXPECT_EQ(classifyTopology(s, q), TopologyClass::Narrow);
}

TEST(TopologyStats, CountChainsPeaksAndRegions) {
  // Two 9 x 9 rooms joined by a corridor one cell wide and 12 cells long: the corridor is one
  // high-centrality chain; each room's far side is a low-centrality region.
  GridMap map(9 + 12 + 9, 9);
  for (int y = 0; y < 9; ++y) {
    for (int x = 9; x < 21; ++x) {
      if (y != 4) map.setBlocked(x, y);
    }
  }
  const TopologyReport rep = analyseMap(map);
  const TopologyStats& s = rep.stats;
  EXPECT_EQ(s.vertices, map.numPassable());
  EXPECT_TRUE(s.exact);
  ASSERT_TRUE(s.free_fraction.has_value());
  EXPECT_DOUBLE_EQ(*s.free_fraction, double(map.numPassable()) / (30.0 * 9.0));
  EXPECT_EQ(s.high_components, 1u);
  EXPECT_EQ(s.high_chains, 1u);
  EXPECT_EQ(s.high_peaks, 0u);
  EXPECT_DOUBLE_EQ(s.high_chain_share, 1.0);
  EXPECT_GE(s.high_vertices, 12u);
  EXPECT_EQ(s.low_regions, 2u);
  EXPECT_EQ(s.large_low_regions, 0u);
  EXPECT_GT(s.bc_cv, 1.05);
  EXPECT_NEAR(s.high_share, double(s.high_vertices) / double(s.vertices), 1e-15);
  EXPECT_NEAR(s.bc_norm_max, s.bc_max / betweennessPairs(s.vertices), 1e-12);
  EXPECT_EQ(rep.topology_class, TopologyClass::Narrow);
}

TEST(TopologyStats, AreasScaleWithResolution) {
  const GridMap map = fourRooms(30, 2);
  const TopologyReport r1 = analyseMap(map, 1);
  const TopologyReport r2 = analyseMap(map, 2);
  EXPECT_DOUBLE_EQ(r2.stats.area_per_vertex, 0.25);
  EXPECT_GT(r2.stats.vertices, 3 * r1.stats.vertices);
  // The same open spaces, measured in cells at both resolutions.
  EXPECT_NEAR(r2.stats.largest_low_region_cells / r1.stats.largest_low_region_cells, 1.0, 0.25);
}

TEST(TopologyStats, RejectBetweennessOfAnotherRoadmap) {
  const auto grid = buildHybridGridRoadmap(GridMap(4, 4), HybridGridParams{});
  BetweennessResult bc;
  bc.raw.assign(3, 0.0);
  bc.normalised.assign(3, 0.0);
  EXPECT_THROW(topologyStats(*grid.roadmap, bc), std::invalid_argument);
}

TEST(AnalyseTopology, EmptyRoadmapIsOpen) {
  const TopologyReport rep = analyseTopology(Roadmap{});
  EXPECT_EQ(rep.stats.vertices, 0u);
  EXPECT_EQ(rep.topology_class, TopologyClass::Open);
}

TEST(AnalyseTopology, GeneratedFamiliesGetTheirClasses) {
  EXPECT_EQ(analyseMap(GridMap(24, 24)).topology_class, TopologyClass::Open);
  EXPECT_EQ(analyseMap(GridMap(40, 12)).topology_class, TopologyClass::Open);
  EXPECT_EQ(analyseMap(GridMap(16, 16), 2).topology_class, TopologyClass::Open);
  for (std::uint64_t seed : {1, 2}) {
    EXPECT_EQ(analyseMap(generated(MapKind::Random, 32, seed, 10)).topology_class,
              TopologyClass::Random);
    EXPECT_EQ(analyseMap(generated(MapKind::Random, 32, seed, 20)).topology_class,
              TopologyClass::Random);
    EXPECT_EQ(analyseMap(generated(MapKind::Room, 32, seed, 7)).topology_class,
              TopologyClass::Narrow);
    EXPECT_EQ(analyseMap(generated(MapKind::Maze, 32, seed, 2)).topology_class,
              TopologyClass::Narrow);
    EXPECT_EQ(analyseMap(generated(MapKind::Maze, 32, seed, 1)).topology_class,
              TopologyClass::Narrow);
  }
  const TopologyReport mixed = analyseMap(fourRooms(50, 2));
  EXPECT_EQ(mixed.topology_class, TopologyClass::Mixed) << mixed.stats.largest_low_region_cells;
  EXPECT_GE(mixed.stats.large_low_regions, 1u);
}

TEST(AnalyseTopology, SampledAboveTheExactLimitAndDeterministic) {
  TopologyParams p;
  p.exact_max_vertices = 500;
  p.samples = 100;
  const GridMap map = generated(MapKind::Room, 32, 3, 7);
  const TopologyReport a = analyseMap(map, 1, p);
  EXPECT_FALSE(a.stats.exact);
  EXPECT_EQ(a.stats.sources, 100u);
  const TopologyReport b = analyseMap(map, 1, p);
  EXPECT_EQ(a.stats.bc_variance, b.stats.bc_variance);
  EXPECT_EQ(a.evidence, b.evidence);
  EXPECT_EQ(a.topology_class, TopologyClass::Narrow);
}

TEST(AnalyseTopology, WorksOnWeightedRoadmaps) {
  // A PRM-like roadmap: random points in a 20 x 20 square, each joined to its 6 nearest, edge
  // durations rounded up from their lengths.
  std::mt19937_64 rng(5);
  RoadmapBuilder b(ConfigSpace::R2);
  std::vector<std::array<double, 2>> pts;
  for (int i = 0; i < 300; ++i) {
    pts.push_back({double(rng() % 20000) / 1000.0, double(rng() % 20000) / 1000.0});
    b.addVertex(pts.back().data());
  }
  for (std::size_t i = 0; i < pts.size(); ++i) {
    std::vector<std::pair<double, std::size_t>> near;
    for (std::size_t j = 0; j < pts.size(); ++j) {
      if (j != i) near.push_back({std::hypot(pts[i][0] - pts[j][0], pts[i][1] - pts[j][1]), j});
    }
    std::partial_sort(near.begin(), near.begin() + 6, near.end());
    for (int k = 0; k < 6; ++k) {
      b.addEdge(VertexId(i), VertexId(near[k].second), Timestep(std::ceil(near[k].first)));
    }
  }
  const Roadmap rm = std::move(b).build();
  ASSERT_FALSE(rm.unitDurations());
  RoadmapSpace space;
  space.area_per_vertex = 400.0 / 300.0;
  const TopologyReport rep = analyseTopology(rm, TopologyParams{}, space);
  EXPECT_EQ(rep.stats.vertices, 300u);
  EXPECT_FALSE(rep.stats.free_fraction.has_value());
  EXPECT_GT(rep.stats.bc_mean, 0.0);
  EXPECT_GE(rep.evidence.size(), 2u);
}

struct Agreement {
  int agree = 0, total = 0;
  std::map<std::string, std::map<std::string, int>> table;
  void add(const std::string& expected, TopologyClass got) {
    ++total;
    agree += expected == topologyClassName(got);
    ++table[expected][topologyClassName(got)];
  }
  std::string text() const {
    std::string s;
    for (const auto& [e, row] : table) {
      s += e + ":";
      for (const auto& [c, k] : row) s += " " + c + "=" + std::to_string(k);
      s += "\n";
    }
    return s;
  }
};

TEST(AnalyseTopology, AgreesWithTheStudysGroupingOfItsMaps) {
  MRMP_REQUIRE_MOVINGAI(dir);
  const std::map<std::string, std::string> study = {
      {"empty-8-8", "open"},
      {"empty-16-16", "open"},
      {"empty-32-32", "open"},
      {"empty-48-48", "open"},
      {"random-32-32-10", "random"},
      {"random-32-32-20", "random"},
      {"random-64-64-10", "random"},
      {"random-64-64-20", "random"},
      {"room-32-32-4", "narrow"},
      {"room-64-64-8", "narrow"},
      {"room-64-64-16", "narrow"},
      {"maze-32-32-2", "narrow"},
      {"maze-32-32-4", "narrow"},
      {"maze-128-128-2", "narrow"},
      {"maze-128-128-10", "narrow"},
      {"Berlin_1_256", "mixed"},
      {"Boston_0_256", "mixed"},
      {"Paris_1_256", "mixed"},
      {"den312d", "mixed"},
      {"den520d", "mixed"},
      {"brc202d", "mixed"},
      {"ht_chantry", "mixed"},
      {"ht_mansion_n", "mixed"},
      {"lak303d", "mixed"},
      {"lt_gallowstemplar_n", "mixed"},
      {"ost003d", "mixed"},
      {"w_woundedcoast", "mixed"},
  };
  Agreement a;
  for (const auto& [name, expected] : study) {
    const auto file = dir / "maps" / (name + ".map");
    if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " missing";
    a.add(expected, analyseMap(loadMovingAiMap(file.string())).topology_class);
  }
  EXPECT_GE(a.agree, 24) << a.text();
}

TEST(AnalyseTopology, AgreesWithTheGeneratorsFamilies) {
  Agreement a;
  for (int side : {16, 32, 64}) {
    a.add("open", analyseMap(GridMap(side, side)).topology_class);
    for (std::uint64_t seed = 1; seed <= (side < 64 ? 2u : 1u); ++seed) {
      for (int pct : {10, 20}) {
        a.add("random", analyseMap(generated(MapKind::Random, side, seed, pct)).topology_class);
      }
      for (int room : {3, 7, 15}) {
        if (room + 1 >= side) continue;
        a.add("narrow", analyseMap(generated(MapKind::Room, side, seed, room)).topology_class);
      }
      for (int corridor : {1, 2, 4}) {
        a.add("narrow", analyseMap(generated(MapKind::Maze, side, seed, corridor)).topology_class);
      }
    }
  }
  // The study's rate: at least 24 of 27.
  EXPECT_GE(a.agree * 27, 24 * a.total) << a.text();
}

}  // namespace
}  // namespace mrmp
