#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "mrmp/error.hpp"
#include "mrmp/grid_map.hpp"
#include "mrmp/roadmaps/hybrid_grid_roadmap.hpp"
#include "mrmp/roadmaps/ompl_lattice_roadmap.hpp"
#include "mrmp/roadmaps/prm_roadmap.hpp"
#include "mrmp/roadmaps/roadmap_builder_types.hpp"

namespace mrmp {
namespace {

constexpr double kPi = 3.14159265358979323846;

// ---- a 10 x 10 world with a wall [4.8, 5.2] x [0, 8] (a gap above y = 8) ----

struct Rect {
  double x0, x1, y0, y1;
};
constexpr Rect kWall{4.8, 5.2, 0.0, 8.0};
constexpr ConfigBounds kBounds{0.0, 10.0, 0.0, 10.0};

bool insideRect(const Rect& r, double x, double y) {
  return x >= r.x0 && x <= r.x1 && y >= r.y0 && y <= r.y1;
}

// Liang-Barsky: whether segment a-b meets the closed rectangle.
bool segmentHitsRect(const Rect& r, const double* a, const double* b) {
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {a[0] - r.x0, r.x1 - a[0], a[1] - r.y0, r.y1 - a[1]};
  double t0 = 0.0, t1 = 1.0;
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0.0) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
  }
  return t0 <= t1;
}

const StateValidity kWallState = [](const double* c) { return !insideRect(kWall, c[0], c[1]); };
const MotionValidity kWallMotion = [](const double* a, const double* b) {
  return !segmentHitsRect(kWall, a, b);
};
const StateValidity kAlwaysValid = [](const double*) { return true; };
const MotionValidity kAlwaysMotion = [](const double*, const double*) { return true; };

PrmParams prm(std::size_t vertices, std::uint64_t seed, unsigned k = 10) {
  PrmParams p;
  p.vertices = vertices;
  p.seed = seed;
  p.k = k;
  return p;
}

void expectIdentical(const Roadmap& a, const Roadmap& b) {
  ASSERT_EQ(a.space(), b.space());
  ASSERT_EQ(a.numVertices(), b.numVertices());
  ASSERT_EQ(a.numEdges(), b.numEdges());
  for (VertexId v = 0; v < a.numVertices(); ++v) {
    for (int i = 0; i < a.dimension(); ++i) ASSERT_EQ(a.config(v)[i], b.config(v)[i]);
  }
  for (EdgeId e = 0; e < a.numEdges(); ++e) {
    ASSERT_EQ(a.source(e), b.source(e));
    ASSERT_EQ(a.target(e), b.target(e));
    ASSERT_EQ(a.duration(e), b.duration(e));
  }
}

bool sameVertices(const Roadmap& a, const Roadmap& b) {
  if (a.numVertices() != b.numVertices()) return false;
  for (VertexId v = 0; v < a.numVertices(); ++v) {
    for (int i = 0; i < a.dimension(); ++i) {
      if (a.config(v)[i] != b.config(v)[i]) return false;
    }
  }
  return true;
}

// Checks the invariants every PRM roadmap of the wall world must satisfy.
void expectWallRoadmapSound(const Roadmap& g, const EdgeTiming& timing) {
  for (VertexId v = 0; v < g.numVertices(); ++v) {
    const double* c = g.config(v);
    EXPECT_TRUE(kWallState(c)) << "vertex " << v;
    EXPECT_GE(c[0], kBounds.min_x);
    EXPECT_LE(c[0], kBounds.max_x);
    EXPECT_GE(c[1], kBounds.min_y);
    EXPECT_LE(c[1], kBounds.max_y);
    if (g.space() == ConfigSpace::SE2) {
      EXPECT_GE(c[2], -kPi);
      EXPECT_LT(c[2], kPi);
    }
  }
  for (EdgeId e = 0; e < g.numEdges(); ++e) {
    const double* a = g.config(g.source(e));
    const double* b = g.config(g.target(e));
    EXPECT_TRUE(kWallMotion(a, b)) << "edge " << e;
    // Independent check: an edge crossing x = 5 passes through the gap above the wall.
    if ((a[0] - 5.0) * (b[0] - 5.0) < 0.0) {
      const double s = (5.0 - a[0]) / (b[0] - a[0]);
      EXPECT_GT(a[1] + s * (b[1] - a[1]), kWall.y1) << "edge " << e << " crosses the wall";
    }
    const EdgeId twin = g.reverse(e);
    ASSERT_NE(twin, kNoEdge) << "edge " << e;
    EXPECT_EQ(g.duration(twin), g.duration(e));
    EXPECT_EQ(g.duration(e), edgeDuration(g.space(), a, b, timing));
  }
}

// The sampler's documented draw: raw 64-bit output, top 53 bits.
double uniform01(std::mt19937_64& engine) { return double(engine() >> 11) * 0x1.0p-53; }

// ---- edgeDuration ----

TEST(EdgeDuration, FollowsTheFormula) {
  const EdgeTiming unit;
  const double o[3] = {0.0, 0.0, 0.0};
  const double p[3] = {2.5, 0.0, 0.0};
  const double q[3] = {3.0, 4.0, 0.0};
  EXPECT_EQ(edgeDuration(ConfigSpace::R2, o, o, unit), 1);
  EXPECT_EQ(edgeDuration(ConfigSpace::R2, o, p, unit), 3);
  EXPECT_EQ(edgeDuration(ConfigSpace::R2, o, q, unit), 5);
  EdgeTiming slow;
  slow.speed = 0.1;
  const double r[2] = {0.3, 0.0};  // 0.3 / 0.1 is 2.9999999999999996: the tolerance gives 3
  EXPECT_EQ(edgeDuration(ConfigSpace::R2, o, r, slow), 3);

  EdgeTiming turn;
  turn.angular_speed = 0.1;
  const double a[3] = {0.0, 0.0, 3.0};
  const double b[3] = {0.0, 0.0, -3.0};  // shortest change 2 pi - 6 = 0.283
  EXPECT_EQ(edgeDuration(ConfigSpace::SE2, a, b, turn), 3);
  EXPECT_EQ(edgeDuration(ConfigSpace::R2, a, b, turn), 1);  // yaw ignored in R2

  const double far[2] = {1e6, 0.0};
  EXPECT_THROW(edgeDuration(ConfigSpace::R2, o, far, unit), InputError);
  EdgeTiming bad;
  bad.speed = 0.0;
  EXPECT_THROW(edgeDuration(ConfigSpace::R2, o, p, bad), InputError);
  bad.speed = 1.0;
  bad.angular_speed = -1.0;
  EXPECT_THROW(edgeDuration(ConfigSpace::SE2, o, p, bad), InputError);
}

// ---- PRM ----

TEST(PrmRoadmap, ExactVertexCountAndSoundEdgesR2) {
  EdgeTiming timing;
  timing.speed = 0.5;
  const Roadmap g =
      buildPrmRoadmap(ConfigSpace::R2, kBounds, kWallState, kWallMotion, prm(300, 7), timing);
  EXPECT_EQ(g.space(), ConfigSpace::R2);
  EXPECT_EQ(g.numVertices(), 300u);
  EXPECT_GT(g.numEdges(), 300u);
  EXPECT_GT(g.maxDuration(), 1);
  expectWallRoadmapSound(g, timing);
}

TEST(PrmRoadmap, ExactVertexCountAndSoundEdgesSE2) {
  EdgeTiming timing;
  timing.speed = 2.0;
  timing.angular_speed = 0.5;
  const Roadmap g =
      buildPrmRoadmap(ConfigSpace::SE2, kBounds, kWallState, kWallMotion, prm(250, 3), timing);
  EXPECT_EQ(g.space(), ConfigSpace::SE2);
  EXPECT_EQ(g.dimension(), 3);
  EXPECT_EQ(g.numVertices(), 250u);
  EXPECT_GT(g.numEdges(), 250u);
  expectWallRoadmapSound(g, timing);
}

TEST(PrmRoadmap, SameSeedSameRoadmapDifferentSeedsDiffer) {
  const EdgeTiming timing;
  for (ConfigSpace space : {ConfigSpace::R2, ConfigSpace::SE2}) {
    const Roadmap a =
        buildPrmRoadmap(space, kBounds, kWallState, kWallMotion, prm(200, 11), timing);
    const Roadmap b =
        buildPrmRoadmap(space, kBounds, kWallState, kWallMotion, prm(200, 11), timing);
    const Roadmap c =
        buildPrmRoadmap(space, kBounds, kWallState, kWallMotion, prm(200, 12), timing);
    expectIdentical(a, b);
    EXPECT_EQ(c.numVertices(), 200u);
    EXPECT_FALSE(sameVertices(a, c));
  }
}

// Cross-process determinism: in a free world the vertices are the documented draws of
// std::mt19937_64(seed) and the edges are each vertex's k nearest earlier vertices, which this
// test computes by brute force.
TEST(PrmRoadmap, MatchesTheDocumentedSamplerAndExactNearestNeighbours) {
  const std::size_t n = 150;
  const unsigned k = 6;
  for (ConfigSpace space : {ConfigSpace::R2, ConfigSpace::SE2}) {
    const ConfigBounds bounds{-2.0, 3.0, 1.0, 5.0};
    const Roadmap g =
        buildPrmRoadmap(space, bounds, kAlwaysValid, kAlwaysMotion, prm(n, 42, k), EdgeTiming{});
    ASSERT_EQ(g.numVertices(), n);
    const int dim = configDimension(space);
    std::mt19937_64 engine(42);
    std::vector<double> expected(n * dim);
    for (std::size_t v = 0; v < n; ++v) {
      double* c = &expected[v * dim];
      c[0] = bounds.min_x + uniform01(engine) * (bounds.max_x - bounds.min_x);
      c[1] = bounds.min_y + uniform01(engine) * (bounds.max_y - bounds.min_y);
      if (dim == 3) {
        c[2] = std::remainder(-kPi + uniform01(engine) * 2.0 * kPi, 2.0 * kPi);
        if (c[2] >= kPi) c[2] -= 2.0 * kPi;
      }
      for (int i = 0; i < dim; ++i) ASSERT_EQ(g.config(VertexId(v))[i], c[i]) << v;
    }
    auto dist = [&](std::size_t a, std::size_t b) {
      const double* p = &expected[a * dim];
      const double* q = &expected[b * dim];
      double d = std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]));
      if (dim == 3) {
        const double t = std::fabs(p[2] - q[2]);
        d += 0.5 * (t > kPi ? 2.0 * kPi - t : t);  // OMPL weighs SO2 by 0.5 in SE2
      }
      return d;
    };
    std::set<std::pair<VertexId, VertexId>> want, got;
    for (std::size_t m = 1; m < n; ++m) {
      std::vector<std::pair<double, std::size_t>> older;
      for (std::size_t o = 0; o < m; ++o) older.emplace_back(dist(m, o), o);
      std::sort(older.begin(), older.end());
      for (std::size_t i = 0; i < std::min<std::size_t>(k, older.size()); ++i) {
        want.emplace(VertexId(older[i].second), VertexId(m));
      }
    }
    for (EdgeId e = 0; e < g.numEdges(); ++e) {
      if (g.source(e) < g.target(e)) got.emplace(g.source(e), g.target(e));
    }
    EXPECT_EQ(got, want);
  }
}

// Lattice points tie at equal distances everywhere: the neighbours must still be each vertex's k
// nearest earlier vertices with ties to the smaller id (PRM and PRM*), every build the same.
TEST(PrmRoadmap, EqualDistancesAreBrokenByTheSmallerVertexId) {
  std::vector<std::vector<double>> lattice;
  for (int y = 0; y < 9; ++y) {
    for (int x = 0; x < 9; ++x) lattice.push_back({double(x), double(y)});
  }
  const std::size_t n = lattice.size();
  const ConfigBounds bounds{-0.5, 8.5, -0.5, 8.5};
  for (bool star : {false, true}) {
    SCOPED_TRACE(star ? "prm*" : "prm");
    PrmParams params = prm(n, 3, 4);
    params.star = star;
    const Roadmap g = buildPrmRoadmapWith(ConfigSpace::R2, bounds, kAlwaysValid, kAlwaysMotion,
                                          params, EdgeTiming{}, lattice);
    ASSERT_EQ(g.numVertices(), n);
    std::set<std::pair<VertexId, VertexId>> want, got;
    for (std::size_t m = 1; m < n; ++m) {
      const std::size_t k =
          star ? std::size_t(std::ceil(std::exp(1.0) * 1.5 * std::log(double(m + 1)))) : 4;
      std::vector<std::pair<double, std::size_t>> older;
      for (std::size_t o = 0; o < m; ++o) {
        older.emplace_back(std::hypot(lattice[m][0] - lattice[o][0], lattice[m][1] - lattice[o][1]),
                           o);
      }
      std::sort(older.begin(), older.end());
      for (std::size_t i = 0; i < std::min(k, older.size()); ++i) {
        want.emplace(VertexId(older[i].second), VertexId(m));
      }
    }
    for (EdgeId e = 0; e < g.numEdges(); ++e) {
      if (g.source(e) < g.target(e)) got.emplace(g.source(e), g.target(e));
    }
    EXPECT_EQ(got, want);
    for (int again = 0; again < 3; ++again) {
      expectIdentical(g, buildPrmRoadmapWith(ConfigSpace::R2, bounds, kAlwaysValid, kAlwaysMotion,
                                             params, EdgeTiming{}, lattice));
    }
  }
}

TEST(PrmRoadmap, RequiredConfigurationsComeFirst) {
  const std::vector<std::vector<double>> required = {
      {1.0, 1.0, 4.0}, {9.0, 1.0, -1.0}, {1.0, 9.0, 0.0}, {9.0, 9.0, kPi}};
  const EdgeTiming timing;
  const Roadmap g = buildPrmRoadmapWith(ConfigSpace::SE2, kBounds, kWallState, kWallMotion,
                                        prm(120, 5), timing, required);
  ASSERT_EQ(g.numVertices(), 120u);
  for (std::size_t i = 0; i < required.size(); ++i) {
    const double* c = g.config(VertexId(i));
    EXPECT_EQ(c[0], required[i][0]);
    EXPECT_EQ(c[1], required[i][1]);
    double yaw = std::remainder(required[i][2], 2.0 * kPi);
    if (yaw >= kPi) yaw -= 2.0 * kPi;
    EXPECT_DOUBLE_EQ(c[2], yaw) << i;
    EXPECT_GT(g.degree(VertexId(i)), 0u) << i;
  }
  EXPECT_NEAR(g.config(0)[2], 4.0 - 2.0 * kPi, 1e-12);
  EXPECT_DOUBLE_EQ(g.config(3)[2], -kPi);
  expectWallRoadmapSound(g, timing);

  const std::vector<std::vector<double>> r2 = {{2.0, 2.0}, {8.0, 2.0}};
  const Roadmap h = buildPrmRoadmapWith(ConfigSpace::R2, kBounds, kWallState, kWallMotion,
                                        prm(60, 5), timing, r2);
  ASSERT_EQ(h.numVertices(), 60u);
  EXPECT_EQ(h.config(0)[0], 2.0);
  EXPECT_EQ(h.config(1)[0], 8.0);
  EXPECT_EQ(h.findEdge(0, 1), kNoEdge);  // the wall separates them
}

TEST(PrmRoadmap, BadRequiredConfigurationsAreInputErrors) {
  const EdgeTiming timing;
  auto build = [&](ConfigSpace space, const std::vector<std::vector<double>>& required,
                   std::size_t vertices = 50) {
    return buildPrmRoadmapWith(space, kBounds, kWallState, kWallMotion, prm(vertices, 1), timing,
                               required);
  };
  try {
    build(ConfigSpace::R2, {{1.0, 1.0}, {5.0, 4.0}});  // inside the wall
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("required configuration 1"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(build(ConfigSpace::R2, {{1.0, 1.0, 0.0}}), InputError);            // wrong size
  EXPECT_THROW(build(ConfigSpace::SE2, {{1.0, 1.0}}), InputError);                // wrong size
  EXPECT_THROW(build(ConfigSpace::R2, {{-1.0, 1.0}}), InputError);                // out of bounds
  EXPECT_THROW(build(ConfigSpace::R2, {{NAN, 1.0}}), InputError);                 // not finite
  EXPECT_THROW(build(ConfigSpace::R2, {{1.0, 1.0}, {2.0, 2.0}}, 1), InputError);  // too many
}

TEST(PrmRoadmap, PrmStarRuns) {
  PrmParams p = prm(300, 9);
  p.star = true;
  p.k = 0;  // ignored by PRM*
  const EdgeTiming timing;
  const Roadmap g = buildPrmRoadmap(ConfigSpace::R2, kBounds, kWallState, kWallMotion, p, timing);
  EXPECT_EQ(g.numVertices(), 300u);
  EXPECT_GT(g.numEdges(), 600u);
  expectWallRoadmapSound(g, timing);
  const Roadmap h = buildPrmRoadmap(ConfigSpace::R2, kBounds, kWallState, kWallMotion, p, timing);
  expectIdentical(g, h);
}

TEST(PrmRoadmap, MaxEdgeLengthIsRespected) {
  PrmParams p = prm(200, 4, 15);
  p.max_edge_length = 1.0;
  const EdgeTiming timing;
  const Roadmap g = buildPrmRoadmap(ConfigSpace::SE2, kBounds, kWallState, kWallMotion, p, timing);
  EXPECT_GT(g.numEdges(), 0u);
  for (EdgeId e = 0; e < g.numEdges(); ++e) {
    const double* a = g.config(g.source(e));
    const double* b = g.config(g.target(e));
    EXPECT_LE(std::hypot(b[0] - a[0], b[1] - a[1]), 1.0);
  }
}

TEST(PrmRoadmap, TimeLimitAndBadParametersAreInputErrors) {
  const EdgeTiming timing;
  PrmParams p = prm(10, 1);
  p.time_limit_s = 0.05;
  const StateValidity never = [](const double*) { return false; };
  try {
    buildPrmRoadmap(ConfigSpace::R2, kBounds, never, kAlwaysMotion, p, timing);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("0 of 10"), std::string::npos) << e.what();
  }
  const auto build = [&](const ConfigBounds& b, const PrmParams& params, const EdgeTiming& t) {
    return buildPrmRoadmap(ConfigSpace::R2, b, kAlwaysValid, kAlwaysMotion, params, t);
  };
  EXPECT_THROW(build({1.0, 1.0, 0.0, 1.0}, prm(10, 1), timing), InputError);
  EXPECT_THROW(build({0.0, 1.0, 0.0, INFINITY}, prm(10, 1), timing), InputError);
  EXPECT_THROW(build(kBounds, prm(10, 1, 0), timing), InputError);
  EdgeTiming stopped;
  stopped.speed = 0.0;
  EXPECT_THROW(build(kBounds, prm(10, 1), stopped), InputError);
  EXPECT_THROW(
      buildPrmRoadmap(ConfigSpace::R2, kBounds, StateValidity{}, kAlwaysMotion, prm(10, 1), timing),
      InputError);
  EXPECT_EQ(build(kBounds, prm(0, 1), timing).numVertices(), 0u);
}

// Sizes over the budget fail before sampling (a billion vertices would run into the time limit).
TEST(PrmRoadmap, SizesOverTheBudgetAreErrorsBeforeSampling) {
  const EdgeTiming timing;
  const auto build = [&](const PrmParams& params) {
    return buildPrmRoadmap(ConfigSpace::R2, kBounds, kAlwaysValid, kAlwaysMotion, params, timing);
  };
  try {
    build(prm(1000000000, 1));
    FAIL() << "expected BudgetError";
  } catch (const BudgetError& e) {
    EXPECT_STREQ(e.what(), "PRM: 1,000,000,000 vertices, over the budget of 20,000,000");
  }
  PrmParams p = prm(100, 1, 50);
  p.budget = BuildBudget::forVertices(400);  // 4,000 edges
  try {
    build(p);
    FAIL() << "expected BudgetError";
  } catch (const BudgetError& e) {
    EXPECT_STREQ(e.what(),
                 "PRM: 100 vertices with k 50 give about 5,000 edges, over the budget "
                 "of 4,000");
  }
  p.k = 40;
  EXPECT_EQ(build(p).numVertices(), 100u);
  p.star = true;  // k = ceil(e (1 + 1/2) log 100) = 19
  p.budget = BuildBudget::forVertices(100);
  EXPECT_THROW(build(p), BudgetError);
}

// ---- lattice roadmap through OMPL ----

GridMap parseRows(const std::vector<std::string>& rows) {
  GridMap m(int(rows[0].size()), int(rows.size()));
  for (int y = 0; y < m.height(); ++y) {
    for (int x = 0; x < m.width(); ++x) m.setBlocked(x, y, rows[y][x] == '@');
  }
  return m;
}

// The square footprint of side 0.5 at (x, y) neither overlaps nor touches a blocked cell (cells
// outside the map count as blocked).
bool footprintFree(const GridMap& map, double x, double y) {
  constexpr double kHalf = 0.25, kEps = 1e-9;
  const int x0 = int(std::ceil(x - kHalf - kEps)) - 1, x1 = int(std::floor(x + kHalf + kEps));
  const int y0 = int(std::ceil(y - kHalf - kEps)) - 1, y1 = int(std::floor(y + kHalf + kEps));
  for (int cy = y0; cy <= y1; ++cy) {
    for (int cx = x0; cx <= x1; ++cx) {
      if (map.blocked(cx, cy)) return false;
    }
  }
  return true;
}

LatticeRoadmapParams latticeFor(const GridMap& map, int r) {
  LatticeRoadmapParams p;
  p.points_x = (map.width() - 1) * r + 1;
  p.points_y = (map.height() - 1) * r + 1;
  p.origin_x = 0.5;
  p.origin_y = 0.5;
  p.spacing = 1.0 / r;
  return p;
}

TEST(OmplLatticeRoadmap, EqualsTheHybridGridRoadmap) {
  const GridMap map = parseRows({
      "@.........",
      "..@.......",
      "..@..@@...",
      "......@..@",
      ".@........",
      "....@...@.",
      "..........",
  });
  const StateValidity valid = [&map](const double* c) { return footprintFree(map, c[0], c[1]); };
  for (int r : {1, 2, 4}) {
    HybridGridParams hp;
    hp.resolution = r;
    const HybridGridRoadmap hybrid = buildHybridGridRoadmap(map, hp);
    const Roadmap& want = *hybrid.roadmap;
    const Roadmap got = buildOmplLatticeRoadmap(latticeFor(map, r), valid, nullptr);
    ASSERT_TRUE(got.lattice().has_value());
    EXPECT_EQ(got.lattice()->width, want.lattice()->width);
    EXPECT_EQ(got.lattice()->height, want.lattice()->height);
    EXPECT_EQ(got.lattice()->spacing, want.lattice()->spacing);
    ASSERT_EQ(got.numVertices(), want.numVertices()) << "r=" << r;
    ASSERT_EQ(got.numEdges(), want.numEdges()) << "r=" << r;
    EXPECT_GT(got.numVertices(), 0u);
    EXPECT_TRUE(got.unitDurations());
    for (VertexId v = 0; v < got.numVertices(); ++v) {
      ASSERT_EQ(got.latticeX(v), want.latticeX(v)) << "r=" << r << " v=" << v;
      ASSERT_EQ(got.latticeY(v), want.latticeY(v)) << "r=" << r << " v=" << v;
      ASSERT_EQ(got.degree(v), want.degree(v)) << "r=" << r << " v=" << v;
      EXPECT_EQ(got.config(v)[0], want.config(v)[0]);
      EXPECT_EQ(got.config(v)[1], want.config(v)[1]);
      EXPECT_EQ(got.latticeVertex(got.latticeX(v), got.latticeY(v)), v);
    }
    for (EdgeId e = 0; e < got.numEdges(); ++e) {
      ASSERT_EQ(got.source(e), want.source(e)) << "r=" << r << " e=" << e;
      ASSERT_EQ(got.target(e), want.target(e)) << "r=" << r << " e=" << e;
    }
    // An always-true motion predicate changes nothing.
    const Roadmap with_motion = buildOmplLatticeRoadmap(latticeFor(map, r), valid, &kAlwaysMotion);
    expectIdentical(with_motion, got);
  }
}

TEST(OmplLatticeRoadmap, EightConnectedAddsDiagonals) {
  LatticeRoadmapParams p;
  p.points_x = 5;
  p.points_y = 4;
  p.origin_x = -1.0;
  p.origin_y = 2.0;
  p.spacing = 0.5;
  const Roadmap four = buildOmplLatticeRoadmap(p, kAlwaysValid, nullptr);
  EXPECT_EQ(four.numVertices(), 20u);
  EXPECT_EQ(four.numEdges(), 2u * (4 * 4 + 5 * 3));
  p.eight_connected = true;
  const Roadmap eight = buildOmplLatticeRoadmap(p, kAlwaysValid, nullptr);
  EXPECT_EQ(eight.numVertices(), 20u);
  EXPECT_EQ(eight.numEdges(), 2u * (4 * 4 + 5 * 3 + 2 * 4 * 3));
  EXPECT_TRUE(eight.unitDurations());
  const VertexId a = eight.latticeVertex(1, 1), b = eight.latticeVertex(2, 2);
  const VertexId c = eight.latticeVertex(3, 1);
  EXPECT_NE(eight.findEdge(a, b), kNoEdge);
  EXPECT_NE(eight.findEdge(c, b), kNoEdge);
  EXPECT_EQ(eight.findEdge(a, c), kNoEdge);
  EXPECT_DOUBLE_EQ(eight.config(b)[0], 0.0);
  EXPECT_DOUBLE_EQ(eight.config(b)[1], 3.0);
}

TEST(OmplLatticeRoadmap, MotionValidityAndIsolatedPoints) {
  LatticeRoadmapParams p;
  p.points_x = 6;
  p.points_y = 3;
  p.eight_connected = true;
  // No motion may cross the line x = 2.5: columns 0..2 and 3..5 become separate.
  const MotionValidity no_crossing = [](const double* a, const double* b) {
    return (a[0] - 2.5) * (b[0] - 2.5) > 0.0;
  };
  const Roadmap g = buildOmplLatticeRoadmap(p, kAlwaysValid, &no_crossing);
  EXPECT_EQ(g.numVertices(), 18u);
  for (EdgeId e = 0; e < g.numEdges(); ++e) {
    EXPECT_EQ(g.latticeX(g.source(e)) <= 2, g.latticeX(g.target(e)) <= 2);
  }
  // A point whose every neighbour is invalid is not a vertex; a single point has no edge.
  const StateValidity holes = [](const double* c) {
    return !(c[1] == 1.0 || (c[1] == 0.0 && c[0] == 1.0) || (c[1] == 2.0 && c[0] == 1.0));
  };
  p.eight_connected = false;
  const Roadmap h = buildOmplLatticeRoadmap(p, holes, nullptr);
  EXPECT_EQ(h.latticeVertex(0, 0), kNoVertex);
  EXPECT_EQ(h.latticeVertex(0, 2), kNoVertex);
  EXPECT_NE(h.latticeVertex(2, 0), kNoVertex);
  EXPECT_EQ(h.numVertices(), 8u);
  p.points_x = p.points_y = 1;
  EXPECT_EQ(buildOmplLatticeRoadmap(p, kAlwaysValid, nullptr).numVertices(), 0u);
}

TEST(OmplLatticeRoadmap, BadParametersAreInputErrors) {
  LatticeRoadmapParams p;
  p.points_x = 0;
  p.points_y = 3;
  EXPECT_THROW(buildOmplLatticeRoadmap(p, kAlwaysValid, nullptr), InputError);
  p.points_x = 3;
  p.spacing = 0.0;
  EXPECT_THROW(buildOmplLatticeRoadmap(p, kAlwaysValid, nullptr), InputError);
  p.spacing = 1.0;
  p.origin_x = NAN;
  EXPECT_THROW(buildOmplLatticeRoadmap(p, kAlwaysValid, nullptr), InputError);
  p.origin_x = 0.0;
  EXPECT_THROW(buildOmplLatticeRoadmap(p, StateValidity{}, nullptr), InputError);
}

TEST(OmplLatticeRoadmap, MorePointsThanTheBudgetIsAnErrorBeforeBuilding) {
  LatticeRoadmapParams p;
  p.points_x = 40000;
  p.points_y = 40000;
  try {
    buildOmplLatticeRoadmap(p, kAlwaysValid, nullptr);
    FAIL() << "expected BudgetError";
  } catch (const BudgetError& e) {
    EXPECT_STREQ(e.what(),
                 "lattice roadmap: 1,600,000,000 lattice points, over the budget of 20,000,000");
  }
  p.points_x = p.points_y = 10;
  p.budget = BuildBudget::forVertices(100);
  EXPECT_EQ(buildOmplLatticeRoadmap(p, kAlwaysValid, nullptr).numVertices(), 100u);
  p.budget = BuildBudget::forVertices(99);
  EXPECT_THROW(buildOmplLatticeRoadmap(p, kAlwaysValid, nullptr), BudgetError);
}

}  // namespace
}  // namespace mrmp
