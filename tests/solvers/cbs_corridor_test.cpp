// Corridor reasoning: the corridors of a roadmap, the range constraint in the constraint table,
// and CBS's corridor branches on instances where agents cross a corridor in opposite
// directions. Random instances against vanilla CBS are in cbs_improvements_test.cpp.

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "cbs_option_checks.hpp"
#include "grid_instances.hpp"
#include "mrmp/constraint.hpp"
#include "mrmp/solvers/constraint_table.hpp"
#include "mrmp/solvers/corridor_reasoning.hpp"
#include "mrmp/solvers/solver_registry.hpp"
#include "solve_check.hpp"

namespace mrmp {
namespace {

using detail::CorridorMap;
using testing::Cells;
using testing::expectValid;
using testing::gridProblem;
using testing::parseRows;
using testing::solveWith;

// Two rooms joined by a corridor of three cells, (3, 1) to (5, 1).
GridMap twoRooms() {
  return parseRows({"...@@@...",  //
                    ".........",  //
                    "...@@@..."});
}

TEST(CorridorMap, FindsTheChainBetweenTwoRoomsAndItsEnds) {
  const Problem p = gridProblem(twoRooms(), 1, {{0, 1, 8, 1}});
  const Roadmap& r = p.instance.roadmap(0);
  const CorridorMap map(r);
  // The three middle cells have exactly two neighbours; so do the rooms' corner cells, each a
  // corridor of its own between two border cells.
  auto vertexAt = [&](int x, int y) { return p.setting->grid->cellVertex(x, y); };
  const std::uint32_t id = map.corridorOf(vertexAt(4, 1));
  ASSERT_NE(id, CorridorMap::kNone);
  EXPECT_EQ(map.corridorOf(vertexAt(3, 1)), id);
  EXPECT_EQ(map.corridorOf(vertexAt(5, 1)), id);
  EXPECT_EQ(map.corridorOf(vertexAt(2, 1)), CorridorMap::kNone);
  EXPECT_EQ(map.corridorOf(vertexAt(6, 1)), CorridorMap::kNone);
  const CorridorMap::Corridor& c = map.corridor(id);
  ASSERT_EQ(c.chain.size(), 3u);
  EXPECT_EQ(c.length(), 4);
  EXPECT_TRUE(c.unit);
  const VertexId ends[2] = {vertexAt(2, 1), vertexAt(6, 1)};
  EXPECT_TRUE((c.end[0] == ends[0] && c.end[1] == ends[1]) ||
              (c.end[0] == ends[1] && c.end[1] == ends[0]));
  // The chain runs from one end to the other.
  const VertexId first = c.end[0] == ends[0] ? vertexAt(3, 1) : vertexAt(5, 1);
  EXPECT_EQ(c.chain.front(), first);
  // A cell with three free neighbours is never in a corridor.
  EXPECT_EQ(map.corridorOf(vertexAt(1, 1)), CorridorMap::kNone);
}

TEST(CorridorMap, RingsAndOpenSpaceHaveNoCorridor) {
  // A ring of degree-2 cells around a block: no ends, so no corridor.
  const Problem ring = gridProblem(parseRows({"...", ".@.", "..."}), 1, {{0, 0, 2, 2}});
  EXPECT_EQ(CorridorMap(ring.instance.roadmap(0)).size(), 0u);
  // A 3 x 3 open room: the corners have two neighbours but both are ends of degree 3, and a
  // chain whose two ends are distinct still is a corridor: one per corner.
  const Problem open = gridProblem(GridMap(3, 3), 1, {{0, 0, 2, 2}});
  const CorridorMap m(open.instance.roadmap(0));
  EXPECT_EQ(m.size(), 4u);
  for (std::size_t i = 0; i < m.size(); ++i) EXPECT_EQ(m.corridor(i).chain.size(), 1u);
}

TEST(CorridorConstraintTable, RangeForbidsTheVertexUpToItsTime) {
  const Problem p = gridProblem(twoRooms(), 1, {{0, 1, 8, 1}});
  const Roadmap& r = p.instance.roadmap(0);
  const VertexId v = p.setting->grid->cellVertex(4, 1);
  ConstraintTable table(v);
  table.add(Constraint{0, ConstraintKind::Range, v, v, 3}, r);
  for (Timestep t = 0; t <= 3; ++t) EXPECT_TRUE(table.vertexForbidden(v, t)) << t;
  EXPECT_FALSE(table.vertexForbidden(v, 4));
  EXPECT_FALSE(table.waitForbidden(v, 1));
  EXPECT_EQ(table.goalFreeFrom(), 4);  // at its goal: the agent arrives after the range
}

// The agents in the two rooms swap sides through the corridor.
std::vector<Cells> swapThroughCorridor() { return {{1, 1, 7, 1}, {7, 1, 1, 1}}; }

TEST(CbsCorridor, OneSplitResolvesTwoAgentsCrossingACorridor) {
  const Problem p = gridProblem(twoRooms(), 1, swapThroughCorridor());
  const SolveResult vanilla = solveWith("cbs", p, 20);
  const SolveResult corridor = solveWith("cbs", p, 20, {{"corridor_reasoning", "true"}});
  ASSERT_TRUE(vanilla.solved());
  ASSERT_TRUE(corridor.solved());
  expectValid(p, corridor);
  EXPECT_EQ(sumOfCosts(corridor.solution), sumOfCosts(vanilla.solution));
  // One agent must wait for the other to leave the corridor: vanilla CBS tries every place and
  // time of the meeting; the corridor branches decide which agent goes first at once.
  EXPECT_LE(corridor.stats.hl_expanded, 3u);
  EXPECT_GT(vanilla.stats.hl_expanded, 3 * corridor.stats.hl_expanded);
}

TEST(CbsCorridor, OptimalWithEveryLowLevelAndResolution) {
  // The two rooms joined also by a longer corridor below, with a third agent, at r = 1; the two
  // rooms alone at r = 2, where footprints on neighbouring lattice points collide.
  const GridMap detour = parseRows({"...@@@...",  //
                                    ".........",  //
                                    "...@@@...",  //
                                    ".@@@@@@@.",  //
                                    "........."});
  const std::vector<std::pair<Problem, std::string>> cases = [&] {
    std::vector<std::pair<Problem, std::string>> c;
    c.emplace_back(gridProblem(detour, 1, {{1, 1, 7, 1}, {7, 1, 1, 1}, {0, 0, 8, 0}}), "detour");
    c.emplace_back(gridProblem(twoRooms(), 2, swapThroughCorridor()), "two rooms r=2");
    return c;
  }();
  for (const auto& [p, name] : cases) {
    const SolveResult vanilla = solveWith("cbs", p, 30, {{"low_level", "sipp"}});
    ASSERT_TRUE(vanilla.solved()) << name;
    for (const char* low_level : {"astar", "sipp"}) {
      SCOPED_TRACE(name + " " + low_level);
      const SolveResult res =
          solveWith("cbs", p, 30, {{"corridor_reasoning", "true"}, {"low_level", low_level}});
      ASSERT_TRUE(res.solved());
      expectValid(p, res);
      EXPECT_EQ(sumOfCosts(res.solution), sumOfCosts(vanilla.solution));
      EXPECT_LT(res.stats.hl_expanded, vanilla.stats.hl_expanded);
    }
  }
}

// Random narrow maps (a third of the cells blocked, so corridors everywhere) at r = 1 and 2:
// corridor reasoning and disjoint splitting, alone and in cbsh, keep vanilla CBS's optimal cost.
TEST(CbsCorridor, OptimalOnRandomNarrowMaps) {
  const int compared = testing::compareWithVanillaOnRandomGrids(
      21, 60,
      [](int trial) {
        return trial % 4 == 3 ? testing::RandomGrid{5, 3, 5, 2, 2}
                              : testing::RandomGrid{7, 5, 11, 4, 1};
      },
      {{"cbs", {{"corridor_reasoning", "true"}}},
       {"cbs", {{"corridor_reasoning", "true"}, {"low_level", "sipp"}}},
       {"cbsh", {}},
       {"cbs", {{"disjoint_splitting", "true"}}},
       {"cbs", {{"disjoint_splitting", "true"}, {"low_level", "sipp"}}},
       {"cbsh", {{"disjoint_splitting", "false"}}}});
  EXPECT_GE(compared, 20);
}

TEST(CbsCorridor, ParameterIsParsedAndRecorded) {
  testing::expectBooleanCbsOption("corridor_reasoning", /*in_cbsh=*/true);
}

}  // namespace
}  // namespace mrmp
