#include "mrmp/envs/roadmap_conflict_checker.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <tuple>

#include "mrmp/envs/fcl_geometric_model.hpp"
#include "mrmp/envs/lattice_conflict_checker.hpp"
#include "mrmp/envs/workspace.hpp"
#include "mrmp/geometry/swept.hpp"
#include "mrmp/error.hpp"
#include "mrmp/validate.hpp"
#include "mrmp/roadmaps/hybrid_grid_roadmap.hpp"

namespace mrmp {
namespace {

// A random walk of `steps` moves (waits included) on `r` from `start`.
Path randomWalk(const Roadmap& r, VertexId start, int steps, std::mt19937_64& rng) {
  Path p{{start, 0}};
  for (int i = 0; i < steps; ++i) {
    const VertexId v = p.back().vertex;
    const std::size_t k = rng() % (r.degree(v) + 1);
    if (k == r.degree(v)) {
      p.push_back({v, p.back().time + 1});
    } else {
      const EdgeId e = r.edgesBegin(v) + EdgeId(k);
      p.push_back({r.target(e), p.back().time + r.duration(e)});
    }
  }
  return p;
}

// On a lattice the table checker must give exactly the stencil checker's answers.
TEST(RoadmapConflictChecker, EqualsTheStencilsOnTheHybridGrid) {
  GridMap map(6, 5);
  map.setBlocked(2, 2);
  map.setBlocked(3, 1);
  for (int r : {1, 2, 4}) {
    for (EdgeCheck check : {EdgeCheck::Midpoint, EdgeCheck::Swept}) {
      SCOPED_TRACE("r=" + std::to_string(r));
      HybridGridParams p;
      p.resolution = r;
      const auto grid = buildHybridGridRoadmap(map, p);
      const auto body = std::make_shared<const RobotBody>(RobotBody::square());
      Instance inst;
      for (int a = 0; a < 3; ++a)
        inst.agents.push_back({grid.roadmap, VertexId(a), VertexId(a), ""});
      const RoadmapConflictChecker table(inst, {body, body, body}, check);
      const LatticeConflictChecker stencil(inst, {body, body, body}, check);
      EXPECT_EQ(table.numTypes(), 1);
      std::mt19937_64 rng(r);
      std::vector<Place> x, y;
      for (int trial = 0; trial < 200; ++trial) {
        const auto nv = grid.roadmap->numVertices();
        Solution sol;
        for (int a = 0; a < 3; ++a)
          sol.push_back(randomWalk(*grid.roadmap, VertexId(rng() % nv), 6, rng));
        const auto c1 = table.firstConflict(sol);
        const auto c2 = stencil.firstConflict(sol);
        ASSERT_EQ(c1.has_value(), c2.has_value());
        if (c1) {
          EXPECT_EQ(c1->t, c2->t);
          EXPECT_EQ(c1->kind, c2->kind);
          EXPECT_EQ(c1->a, c2->a);
          EXPECT_EQ(c1->b, c2->b);
          EXPECT_EQ(c1->place_a, c2->place_a);
          EXPECT_EQ(c1->place_b, c2->place_b);
        }
        EXPECT_EQ(table.pathsConflict(0, sol[0], 1, sol[1]),
                  stencil.pathsConflict(0, sol[0], 1, sol[1]));
        const Place s = vertexPlace(sol[0].back().vertex);
        x.clear();
        y.clear();
        table.conflictingStates(0, s, 1, x);
        stencil.conflictingStates(0, s, 1, y);
        auto order = [](const Place& a, const Place& b) {
          return std::tie(a.vertex, a.edge, a.step) < std::tie(b.vertex, b.edge, b.step);
        };
        std::sort(x.begin(), x.end(), order);
        std::sort(y.begin(), y.end(), order);
        EXPECT_EQ(x, y);
        const VertexId u = sol[0][0].vertex, w = sol[0][1].vertex;
        const Place m = u == w ? vertexPlace(u) : Place{u, grid.roadmap->findEdge(u, w), 0};
        x.clear();
        y.clear();
        table.conflictingMotions(0, m, 1, x);
        stencil.conflictingMotions(0, m, 1, y);
        std::sort(x.begin(), x.end(), order);
        std::sort(y.begin(), y.end(), order);
        EXPECT_EQ(x, y);
      }
    }
  }
}

// Multi-timestep edges and two robot types: the table agrees with the geometry itself.
TEST(RoadmapConflictChecker, AgreesWithTheGeometryOnMultiStepEdgesAndMixedTeams) {
  // A small SE2 roadmap: a ring of vertices with long and short edges.
  RoadmapBuilder b(ConfigSpace::SE2);
  const int n = 8;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * 3.14159265358979 * i / n;
    const double c[3] = {2 + 1.5 * std::cos(a), 2 + 1.5 * std::sin(a), a};
    b.addVertex(c);
  }
  for (int i = 0; i < n; ++i) b.addEdge(VertexId(i), VertexId((i + 1) % n), 1 + i % 3);
  b.addEdge(0, 4, 3);
  b.addEdge(2, 6, 4);
  auto roadmap = std::make_shared<const Roadmap>(std::move(b).build());
  const auto car = std::make_shared<const RobotBody>(
      "car", std::vector<Shape>{Shape::box(0.8, 0.3, 0.5)}, ConfigSpace::SE2);
  const auto disc = std::make_shared<const RobotBody>(
      "disc", std::vector<Shape>{Shape::cylinder(0.3, 0.5)}, ConfigSpace::SE2);
  Instance inst;
  inst.agents = {{roadmap, 0, 0, ""}, {roadmap, 1, 1, ""}};
  for (EdgeCheck check : {EdgeCheck::Midpoint, EdgeCheck::Swept}) {
    const RoadmapConflictChecker checker(inst, {car, disc}, check);
    EXPECT_EQ(checker.numTypes(), 2);
    const FclGeometricModel geometry(Workspace{}, {car, disc});
    ValidationOptions vo;
    vo.edge_check = check;
    vo.check_obstacles = false;
    std::mt19937_64 rng(5);
    int conflicts = 0;
    for (int trial = 0; trial < 150; ++trial) {
      Solution sol = {randomWalk(*roadmap, VertexId(rng() % n), 4, rng),
                      randomWalk(*roadmap, VertexId(rng() % n), 4, rng)};
      Instance two = inst;
      two.agents[0].start = sol[0].front().vertex;
      two.agents[0].goal = sol[0].back().vertex;
      two.agents[1].start = sol[1].front().vertex;
      two.agents[1].goal = sol[1].back().vertex;
      const bool geo = !validateSolution(two, sol, geometry, vo).valid;
      const bool table = checker.firstConflict(sol).has_value();
      EXPECT_EQ(table, geo) << "trial " << trial;
      EXPECT_EQ(checker.pathsConflict(0, sol[0], 1, sol[1]), geo);
      conflicts += geo;
    }
    EXPECT_GT(conflicts, 10);
    EXPECT_LT(conflicts, 140);
  }
}

// Robot types of every kind of geometry: a disc, a car of two boxes, a wedge-shaped mesh prism.
std::vector<std::shared_ptr<const RobotBody>> mixedBodies() {
  auto wedge = std::make_shared<TriangleMesh>();
  wedge->vertices = {{0.3, 0, -0.1}, {-0.3, 0.2, -0.1}, {-0.3, -0.2, -0.1},
                     {0.3, 0, 0.1},  {-0.3, 0.2, 0.1},  {-0.3, -0.2, 0.1}};
  wedge->triangles = {{0, 2, 1}, {3, 4, 5}, {0, 1, 4}, {0, 4, 3},
                      {1, 2, 5}, {1, 5, 4}, {2, 0, 3}, {2, 3, 5}};
  Eigen::Isometry3d cabin = Eigen::Isometry3d::Identity();
  cabin.translate(Eigen::Vector3d(-0.1, 0, 0.25));
  return {
      std::make_shared<const RobotBody>("disc", std::vector<Shape>{Shape::cylinder(0.25, 0.2)},
                                        ConfigSpace::SE2),
      std::make_shared<const RobotBody>(
          "car", std::vector<Shape>{Shape::box(0.8, 0.4, 0.3), Shape::box(0.3, 0.3, 0.2, cabin)},
          ConfigSpace::SE2),
      std::make_shared<const RobotBody>("wedge", std::vector<Shape>{Shape::meshShape(wedge)},
                                        ConfigSpace::SE2)};
}

// A random SE2 roadmap: n vertices in a small square, each joined to its 3 nearest, with
// durations from the distance and the turn (up to 3 timesteps): dense enough for many
// conflicts and near misses.
std::shared_ptr<const Roadmap> randomSe2Roadmap(int n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> xy(0, 2.5), yaw(-3.1, 3.1);
  std::vector<std::array<double, 3>> c(n);
  RoadmapBuilder b(ConfigSpace::SE2);
  for (auto& v : c) {
    v = {xy(rng), xy(rng), yaw(rng)};
    b.addVertex(v.data());
  }
  std::set<std::pair<int, int>> joined;
  for (int i = 0; i < n; ++i) {
    std::vector<std::pair<double, int>> near;
    for (int j = 0; j < n; ++j) {
      if (j != i) near.push_back({std::hypot(c[i][0] - c[j][0], c[i][1] - c[j][1]), j});
    }
    std::sort(near.begin(), near.end());
    for (int k = 0; k < 3; ++k) {
      const int j = near[k].second;
      if (!joined.insert({std::min(i, j), std::max(i, j)}).second) continue;
      const Timestep d = Timestep(std::min(3.0, std::ceil(near[k].first / 0.8)));
      b.addEdge(VertexId(i), VertexId(j), std::max<Timestep>(1, d));
    }
  }
  return std::make_shared<const Roadmap>(std::move(b).build());
}

// The places of a roadmap with their poses at the start, middle and end of their timestep.
struct PlaceList {
  std::vector<Place> states, motions;
  std::vector<Pose2> state_pose, from, mid, to;
};

PlaceList placesOf(const Roadmap& r, const RobotBody& body) {
  PlaceList l;
  double c[3];
  auto pose = [&](const Place& p, double frac) {
    if (p.atVertex()) return body.pose(r.config(p.vertex));
    r.interpolate(p.edge, (p.step + frac) / r.duration(p.edge), c);
    return body.pose(c);
  };
  for (VertexId v = 0; v < r.numVertices(); ++v) {
    l.states.push_back(vertexPlace(v));
    l.motions.push_back(vertexPlace(v));
  }
  for (EdgeId e = 0; e < r.numEdges(); ++e) {
    for (Timestep k = 0; k < r.duration(e); ++k) {
      if (k > 0) l.states.push_back(Place{r.source(e), e, k});
      l.motions.push_back(Place{r.source(e), e, k});
    }
  }
  for (const Place& p : l.states) l.state_pose.push_back(pose(p, 0.0));
  for (const Place& p : l.motions) {
    l.from.push_back(pose(p, 0.0));
    l.mid.push_back(pose(p, 0.5));
    l.to.push_back(pose(p, 1.0));
  }
  return l;
}

bool placeOrder(const Place& a, const Place& b) {
  return std::tie(a.vertex, a.edge, a.step) < std::tie(b.vertex, b.edge, b.step);
}

// The conflicts of every place of agent a with agent b's places, by the straightforward build the
// tables replace: every pair of places tested with FCL alone (collide and sweptCollide; swept
// motions behind the same bound on the centres' closest approach), no broadphase, no outlines.
std::vector<std::vector<Place>> referenceRows(const Roadmap& ra, const RobotBody& xa,
                                              const Roadmap& rb, const RobotBody& xb,
                                              EdgeCheck check) {
  const PlaceList pa = placesOf(ra, xa), pb = placesOf(rb, xb);
  const RigidBody& ba = xa.robotBody();
  const RigidBody& bb = xb.robotBody();
  const double reach = xa.radius() + xb.radius();
  std::vector<std::vector<Place>> rows;
  for (std::size_t i = 0; i < pa.states.size(); ++i) {
    rows.emplace_back();
    for (std::size_t j = 0; j < pb.states.size(); ++j) {
      if (collide(ba, pa.state_pose[i], bb, pb.state_pose[j])) rows.back().push_back(pb.states[j]);
    }
  }
  for (std::size_t i = 0; i < pa.motions.size(); ++i) {
    rows.emplace_back();
    for (std::size_t j = 0; j < pb.motions.size(); ++j) {
      bool hit;
      if (check == EdgeCheck::Midpoint) {
        hit = collide(ba, pa.mid[i], bb, pb.mid[j]);
      } else {
        const Pose2 &a0 = pa.from[i], &a1 = pa.to[i], &b0 = pb.from[j], &b1 = pb.to[j];
        const double dx = b0.x - a0.x, dy = b0.y - a0.y;
        const double wx = (b1.x - b0.x) - (a1.x - a0.x);
        const double wy = (b1.y - b0.y) - (a1.y - a0.y);
        const double ww = wx * wx + wy * wy;
        const double s = ww > 0 ? std::clamp(-(dx * wx + dy * wy) / ww, 0.0, 1.0) : 0.0;
        const double ex = dx + s * wx, ey = dy + s * wy;
        hit = ex * ex + ey * ey <= reach * reach && sweptCollide(ba, a0, a1, bb, b0, b1);
      }
      if (hit) rows.back().push_back(pb.motions[j]);
    }
  }
  for (auto& r : rows) std::sort(r.begin(), r.end(), placeOrder);
  return rows;
}

// The tables (built with a broadphase, outline tests and threads) equal the reference build
// exactly, on random roadmaps of a mixed team, for both edge checks and several seeds.
TEST(RoadmapConflictChecker, TablesEqualTheAllPairsReferenceBuild) {
  const auto bodies = mixedBodies();
  for (std::uint64_t seed : {1, 2, 3}) {
    std::mt19937_64 rng(seed);
    const auto r0 = randomSe2Roadmap(10, rng), r1 = randomSe2Roadmap(10, rng);
    // Three types: the disc and the car on r0, the wedge on r1.
    Instance inst;
    inst.agents = {{r0, 0, 0, ""}, {r0, 1, 1, ""}, {r1, 2, 2, ""}};
    for (EdgeCheck check : {EdgeCheck::Midpoint, EdgeCheck::Swept}) {
      std::vector<std::vector<std::vector<Place>>> want;  // by (a, b)
      std::size_t conflicts = 0;
      for (AgentId a = 0; a < 3; ++a) {
        for (AgentId b = 0; b < 3; ++b) {
          want.push_back(referenceRows(*inst.agents[a].roadmap, *bodies[a], *inst.agents[b].roadmap,
                                       *bodies[b], check));
          for (const auto& r : want.back()) conflicts += r.size();
        }
      }
      EXPECT_GT(conflicts, 1000u);
      for (unsigned threads : {1u, 3u}) {
        SCOPED_TRACE("seed " + std::to_string(seed) + (check == EdgeCheck::Swept ? " swept" : "") +
                     " threads " + std::to_string(threads));
        RoadmapConflictOptions options;
        options.threads = threads;
        const RoadmapConflictChecker checker(inst, bodies, check, nullptr, {}, options);
        std::vector<Place> got;
        for (AgentId a = 0; a < 3; ++a) {
          const Roadmap& ra = *inst.agents[a].roadmap;
          const PlaceList pa = placesOf(ra, *bodies[a]);
          for (AgentId b = 0; b < 3; ++b) {
            const auto& rows = want[a * 3 + b];
            for (std::size_t i = 0; i < pa.states.size() + pa.motions.size(); ++i) {
              got.clear();
              if (i < pa.states.size()) {
                checker.conflictingStates(a, pa.states[i], b, got);
              } else {
                checker.conflictingMotions(a, pa.motions[i - pa.states.size()], b, got);
              }
              std::sort(got.begin(), got.end(), placeOrder);
              ASSERT_EQ(got, rows[i]) << "agents " << a << ", " << b << " row " << i;
            }
          }
        }
      }
    }
  }
}

// The outline tests never exclude a pair FCL would report, and the swept test with outlines
// gives exactly sweptCollide's answers, on random motions of every pair of the mixed bodies.
TEST(RoadmapConflictChecker, OutlineTestsGiveTheSameAnswersAsFcl) {
  const auto bodies = mixedBodies();
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> xy(-0.9, 0.9), yaw(-3.1, 3.1), step(-0.7, 0.7);
  for (const auto& x : bodies) {
    for (const auto& y : bodies) {
      const RigidBody& a = x->robotBody();
      const RigidBody& b = y->robotBody();
      const PlanarOutline oa(a), ob(b);
      int hits = 0, apart = 0;
      for (int trial = 0; trial < 400; ++trial) {
        const Pose2 a0{xy(rng), xy(rng), yaw(rng)}, b0{xy(rng), xy(rng), yaw(rng)};
        const Pose2 a1{a0.x + step(rng), a0.y + step(rng), a0.yaw + step(rng)};
        const Pose2 b1{b0.x + step(rng), b0.y + step(rng), b0.yaw + step(rng)};
        if (surelyApart(oa, a0, ob, b0)) {
          EXPECT_FALSE(collide(a, a0, b, b0)) << x->name() << " " << y->name() << " " << trial;
        }
        const bool swept = sweptCollide(a, a0, a1, b, b0, b1);
        if (sweptSurelyApart(a, oa, a0, a1, b, ob, b0, b1)) {
          EXPECT_FALSE(swept) << x->name() << " " << y->name() << " " << trial;
          ++apart;
        }
        EXPECT_EQ(sweptCollide(a, oa, a0, a1, b, ob, b0, b1), swept)
            << x->name() << " " << y->name() << " " << trial;
        hits += swept;
      }
      EXPECT_GT(hits, 40) << x->name() << " " << y->name();
      EXPECT_GT(apart, 40) << x->name() << " " << y->name();
    }
  }
}

TEST(RoadmapConflictChecker, NeedsABodyPerAgent) {
  RoadmapBuilder b(ConfigSpace::R2);
  const double c[2] = {0, 0};
  b.addVertex(c);
  Instance inst;
  inst.agents = {{std::make_shared<const Roadmap>(std::move(b).build()), 0, 0, ""}};
  EXPECT_THROW(RoadmapConflictChecker(inst, {}), InputError);
  EXPECT_THROW(RoadmapConflictChecker(inst, {nullptr}), InputError);
}

}  // namespace
}  // namespace mrmp
