// The conflict avoidance table's counting and the team view's incremental bookkeeping, checked
// against the conflict model queried directly.

#include "mrmp/solvers/team_view.hpp"

#include <gtest/gtest.h>

#include <map>
#include <random>

#include "mrmp/envs/problem.hpp"

namespace mrmp {
namespace {

using Kind = Reservation::Kind;

TEST(ConflictAvoidanceTable, CountsAddedEntriesAndForgetsRemovedOnes) {
  ConflictAvoidanceTable cat;
  EXPECT_TRUE(cat.empty());
  const std::vector<Reservation> a = {{Kind::Vertex, false, 3, 5},
                                      {Kind::Edge, false, 7, 5},
                                      {Kind::Wait, false, 3, 4},
                                      {Kind::Vertex, true, 9, 6}};
  const std::vector<Reservation> b = {{Kind::Vertex, false, 3, 5}, {Kind::Vertex, true, 9, 2}};
  cat.add(a);
  cat.add(b);
  EXPECT_EQ(cat.atVertex(3, 5), 2u);
  EXPECT_EQ(cat.atVertex(3, 4), 0u);
  EXPECT_EQ(cat.onEdge(7, 5), 1u);
  EXPECT_EQ(cat.onEdge(7, 4), 0u);
  EXPECT_EQ(cat.onWait(3, 4), 1u);
  EXPECT_EQ(cat.atVertex(9, 1), 0u);
  EXPECT_EQ(cat.atVertex(9, 2), 1u);    // b's permanent entry from 2 on
  EXPECT_EQ(cat.atVertex(9, 100), 2u);  // both from 6 on
  EXPECT_GE(cat.lastTime(), 6);
  cat.remove(a);
  EXPECT_EQ(cat.atVertex(3, 5), 1u);
  EXPECT_EQ(cat.onEdge(7, 5), 0u);
  EXPECT_EQ(cat.onWait(3, 4), 0u);
  EXPECT_EQ(cat.atVertex(9, 100), 1u);
  cat.remove(b);
  EXPECT_TRUE(cat.empty());
  EXPECT_EQ(cat.atVertex(9, 100), 0u);
}

TEST(ConflictAvoidanceTable, ManyAddsAndRemovesLeaveExactCounts) {
  // Enough churn to make the table compact its stale keys several times.
  ConflictAvoidanceTable cat;
  const std::vector<Reservation> keep = {{Kind::Vertex, false, 1, 1}, {Kind::Edge, true, 2, 3}};
  cat.add(keep);
  for (int round = 0; round < 50; ++round) {
    std::vector<Reservation> churn;
    for (int i = 0; i < 500; ++i) {
      churn.push_back({Kind::Vertex, false, std::uint32_t(i), round * 1000 + i});
    }
    cat.add(churn);
    EXPECT_EQ(cat.atVertex(7, round * 1000 + 7), 1u);
    cat.remove(churn);
    EXPECT_EQ(cat.atVertex(7, round * 1000 + 7), 0u);
  }
  EXPECT_EQ(cat.atVertex(1, 1), 1u);
  EXPECT_EQ(cat.onEdge(2, 3), 1u);
  EXPECT_EQ(cat.onEdge(2, 1000), 1u);
  EXPECT_FALSE(cat.empty());
}

TEST(ConflictAvoidanceTable, AgreesWithAReferenceModelUnderRandomAddsAndRemoves) {
  // Batches of random entries (any order of times, repeated keys, permanent ones) added and
  // later removed in random order; every query is compared with a plain map of counts.
  std::mt19937 rng(7);
  ConflictAvoidanceTable cat;
  std::map<std::tuple<int, std::uint32_t, Timestep, bool>, int> model;
  std::vector<std::vector<Reservation>> batches;
  auto apply = [&](const std::vector<Reservation>& rs, int delta) {
    for (const Reservation& r : rs) model[{int(r.kind), r.id, r.t, r.permanent}] += delta;
  };
  auto expected = [&](int kind, std::uint32_t id, Timestep t) {
    int n = 0;
    for (const auto& [k, c] : model) {
      const auto& [kk, kid, kt, perm] = k;
      if (kk == kind && kid == id && (perm ? t >= kt : t == kt)) n += c;
    }
    return std::uint32_t(n);
  };
  for (int step = 0; step < 300; ++step) {
    if (batches.empty() || rng() % 3 != 0) {
      std::vector<Reservation> b;
      for (int i = 0; i < 20; ++i) {
        b.push_back({Reservation::Kind(rng() % 3), rng() % 12 == 0, std::uint32_t(rng() % 6),
                     Timestep(rng() % 15)});
      }
      cat.add(b);
      apply(b, +1);
      batches.push_back(std::move(b));
    } else {
      const std::size_t i = rng() % batches.size();
      cat.remove(batches[i]);
      apply(batches[i], -1);
      batches.erase(batches.begin() + std::ptrdiff_t(i));
    }
    for (std::uint32_t id = 0; id < 6; ++id) {
      for (Timestep t = 0; t < 17; ++t) {
        ASSERT_EQ(cat.atVertex(id, t), expected(0, id, t)) << "step " << step;
        ASSERT_EQ(cat.onEdge(id, t), expected(1, id, t)) << "step " << step;
        ASSERT_EQ(cat.onWait(id, t), expected(2, id, t)) << "step " << step;
      }
    }
    EXPECT_EQ(cat.empty(), batches.empty());
    Timestep last = -1;
    for (const auto& [k, c] : model) {
      if (c > 0) last = std::max(last, std::get<2>(k));
    }
    EXPECT_EQ(cat.lastTime(), last) << "step " << step;
  }
}

Problem openProblem(int resolution, int agents) {
  GridMap map(6, 6);
  GridSettings settings;
  settings.resolution = resolution;
  auto setting = buildGridSetting(map, settings);
  Scenario scen;
  scen.file = "view.scen";
  const int cells[4][4] = {{0, 0, 5, 5}, {5, 0, 0, 5}, {0, 5, 5, 0}, {5, 5, 0, 0}};
  for (int i = 0; i < agents; ++i) {
    ScenarioEntry e;
    e.map_width = e.map_height = 6;
    e.start_x = cells[i][0];
    e.start_y = cells[i][1];
    e.goal_x = cells[i][2];
    e.goal_y = cells[i][3];
    e.line = i + 2;
    scen.entries.push_back(e);
  }
  return buildGridProblem(setting, scen, agents);
}

// A path of `steps` moves along the roadmap's first edges from `start`.
Path walk(const Roadmap& r, VertexId start, int steps) {
  Path p{{start, 0}};
  for (int t = 1; t <= steps; ++t) {
    const VertexId v = p.back().vertex;
    p.push_back({r.target(r.edgesBegin(v)), t});
  }
  return p;
}

TEST(TeamView, FollowsThePathsItIsGivenAndCountsGeometricNeighbours) {
  const Problem p = openProblem(4, 3);
  const Roadmap& r = p.instance.roadmap(0);
  const ConflictChecker& checker = *p.conflicts;
  EXPECT_EQ(checker.robotType(0), checker.robotType(2));
  TeamView view(checker, p.instance, true);
  const Path p1 = walk(r, p.instance.agents[1].start, 6);
  const Path p2 = walk(r, p.instance.agents[2].start, 3);
  view.set(1, 10, p1);
  view.set(2, 20, p2);
  EXPECT_EQ(view.pathId(1), 10u);
  EXPECT_EQ(view.pathId(0), TeamView::kNoPath);

  std::vector<Reservation> direct;
  reservationsFor(checker, 0, 1, r, p1, direct);
  ASSERT_EQ(view.reservations(0, 1).size(), direct.size());

  // At r = 4 a robot half a cell wide collides with one a lattice step away: the table counts
  // that neighbour, not only the vertex itself.
  const VertexId rest = p2.back().vertex;
  std::vector<Place> around;
  checker.conflictingStates(2, vertexPlace(rest), 0, around);
  ASSERT_GT(around.size(), 1u);
  const ConflictAvoidanceTable* cat = view.avoidance(0);
  ASSERT_NE(cat, nullptr);
  for (const Place& q : around) EXPECT_GE(cat->atVertex(q.vertex, 50), 1u);

  TeamView only1(checker, p.instance, true);
  only1.set(1, 10, p1);
  view.suspend(2);  // now only agent 1 counts
  for (const Place& q : around) {
    EXPECT_EQ(view.avoidance(0)->atVertex(q.vertex, 50),
              only1.avoidance(0)->atVertex(q.vertex, 50));
  }
  view.resume(2);
  for (const Place& q : around) EXPECT_GE(view.avoidance(0)->atVertex(q.vertex, 50), 1u);

  // Replacing a path takes the old one out.
  const Path moved = walk(r, p.instance.agents[2].start, 0);
  view.set(2, 21, moved);
  std::vector<Place> now;
  checker.conflictingStates(2, vertexPlace(moved.back().vertex), 0, now);
  for (const Place& q : now) EXPECT_GE(view.avoidance(0)->atVertex(q.vertex, 50), 1u);
  std::size_t total = 0;
  for (const Place& q : around) total += view.avoidance(0)->atVertex(q.vertex, 50);
  std::size_t from_agent_1 = 0;
  for (const Place& q : around) from_agent_1 += only1.avoidance(0)->atVertex(q.vertex, 50);
  std::size_t from_moved = 0;
  {
    TeamView only2(checker, p.instance, true);
    only2.set(2, 21, moved);
    for (const Place& q : around) from_moved += only2.avoidance(0)->atVertex(q.vertex, 50);
  }
  EXPECT_EQ(total, from_agent_1 + from_moved);
}

TEST(TeamView, WithoutAvoidanceKeepsReservationsOnly) {
  const Problem p = openProblem(2, 2);
  TeamView view(*p.conflicts, p.instance, false);
  view.set(1, 0, walk(p.instance.roadmap(1), p.instance.agents[1].start, 2));
  EXPECT_EQ(view.avoidance(0), nullptr);
  EXPECT_FALSE(view.reservations(0, 1).empty());
}

}  // namespace
}  // namespace mrmp
