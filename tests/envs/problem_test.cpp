#include "mrmp/envs/problem.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "mrmp/envs/movingai.hpp"
#include "mrmp/envs/problem_file.hpp"
#include "mrmp/error.hpp"
#include "mrmp/roadmaps/hybrid_grid_roadmap.hpp"
#include "problem_fixture.hpp"
#include "test_support.hpp"

namespace mrmp {
namespace {

namespace fs = std::filesystem;

const fs::path kRoot = MRMP_SOURCE_DIR;

std::string urdf(const std::string& name) {
  return fs::weakly_canonical(kRoot / "robots/models" / name).string();
}

AgentSpec robot(const std::string& name, const std::string& model, std::vector<double> start,
                std::vector<double> goal) {
  AgentSpec a;
  a.name = name;
  a.robot.urdf = urdf(model);
  a.start = std::move(start);
  a.goal = std::move(goal);
  return a;
}

// Two URDF robots (a disc and a car) crossing the bundled warehouse on PRMs, filled in code.
ProblemSpec warehouseSpec() {
  ProblemSpec spec;
  spec.name = "warehouse-pair";
  MeshObstacle mesh;
  mesh.file = (kRoot / "envs/data/warehouse.obj").string();
  spec.workspace.meshes.push_back(mesh);
  spec.workspace.bounds = {0, 0, 10, 10};
  spec.agents.push_back(robot("disc", "disc.urdf", {1, 1, 0}, {9, 9, 0}));
  spec.agents.push_back(robot("car", "car.urdf", {2.5, 3.65, 0}, {7.5, 6.35, 3.14}));
  spec.roadmap.kind = RoadmapKind::Prm;
  spec.roadmap.vertices = 120;
  spec.roadmap.k = 8;
  spec.roadmap.max_edge_length = 2.0;
  spec.roadmap.seed = 7;
  spec.edge_check = EdgeCheck::Swept;
  return spec;
}

// warehouseSpec as a problem file.
std::string warehouseYaml() {
  return "name: warehouse-pair\nworkspace:\n  meshes: [{file: " +
         (kRoot / "envs/data/warehouse.obj").string() +
         "}]\n  bounds: [0, 0, 10, 10]\nrobots:\n  - {name: disc, urdf: " + urdf("disc.urdf") +
         ", start: [1, 1, 0], goal: [9, 9, 0]}\n  - {name: car, urdf: " + urdf("car.urdf") +
         ", start: [2.5, 3.65, 0], goal: [7.5, 6.35, 3.14]}\n"
         "roadmap: {kind: prm, vertices: 120, k: 8, max_edge_length: 2.0, seed: 7}\n"
         "edge_check: swept\n";
}

class ProblemModel : public testing::ScratchFolderTest {};

TEST_F(ProblemModel, ASpecFilledInCodeBuildsAndSolves) {
  const Problem p = buildProblem(warehouseSpec());
  ASSERT_TRUE(p.built());
  EXPECT_EQ(p.name, "warehouse-pair");
  EXPECT_EQ(p.instance.size(), 2u);
  EXPECT_EQ(p.setting->types.size(), 2u);
  EXPECT_EQ(p.instance.agents[1].name, "car");
  EXPECT_EQ(p.cost_unit, 1.0);
  EXPECT_EQ(p.representation.kind, RoadmapKind::Prm);
  EXPECT_EQ(p.representation.vertices, 240u);  // 120 per robot type
  EXPECT_GT(p.representation.edges, 0u);
  EXPECT_GT(p.representation.roadmap_s, 0.0);
  const auto& params = p.representation.params;
  EXPECT_NE(std::find(params.begin(), params.end(),
                      std::make_pair(std::string("vertices"), std::string("120"))),
            params.end());
  testing::expectSolvedAndValid(p, "cbs", EdgeCheck::Swept);
}

TEST_F(ProblemModel, TheSameSpecWrittenAsYamlParsesEqual) {
  const std::string file = write("pair.yaml", warehouseYaml());
  const ProblemSpec parsed = parseProblemFile(file);
  EXPECT_EQ(parsed.source, file);
  EXPECT_EQ(parsed.agents[1].line, 7);
  EXPECT_TRUE(parsed == warehouseSpec());
  ProblemSpec other = warehouseSpec();
  other.agents[1].goal[2] = 0;
  EXPECT_FALSE(parsed == other);
  other = warehouseSpec();
  other.roadmap.k = 9;
  EXPECT_FALSE(parsed == other);
  // Built from the file or from code: the same roadmaps.
  const Problem a = buildProblem(parsed);
  const Problem b = buildProblem(warehouseSpec());
  for (AgentId i = 0; i < a.instance.size(); ++i) {
    ASSERT_EQ(a.instance.roadmap(i).numVertices(), b.instance.roadmap(i).numVertices());
    ASSERT_EQ(a.instance.roadmap(i).numEdges(), b.instance.roadmap(i).numEdges());
  }
}

TEST_F(ProblemModel, AMovingAiSpecBuildsTheHybridGridRoadmap) {
  const std::string map_file = (testing::dataDir() / "blocked.map").string();
  const GridMap map = loadMovingAiMap(map_file);
  for (int r : {1, 2, 4}) {
    SCOPED_TRACE("r=" + std::to_string(r));
    GridSettings settings;
    settings.resolution = r;
    const auto setting = buildGridSetting(map, settings);
    HybridGridParams hp;
    hp.resolution = r;
    const HybridGridRoadmap direct = buildHybridGridRoadmap(map, hp);
    EXPECT_EQ(setting->representation.vertices, direct.roadmap->numVertices());
    EXPECT_EQ(setting->representation.edges, direct.roadmap->numEdges());
    EXPECT_EQ(setting->cost_unit, double(r));
    EXPECT_EQ(setting->representation.kind, RoadmapKind::Grid);
  }
  // The open 4x4 map and its scenario: agents at their cells' centres, one setting shared.
  const ProblemSpec spec =
      movingAiSpec((testing::dataDir() / "open-4x4.map").string(),
                   (testing::dataDir() / "open-4x4.scen").string(), 2, GridSettings{});
  ASSERT_EQ(spec.agents.size(), 2u);
  EXPECT_EQ(spec.agents[0].line, 2);
  const auto setting = buildSetting(spec);
  EXPECT_EQ(setting->representation.vertices, 16u);
  const Problem one = buildProblem(setting, {spec.agents[0]});
  const Problem two = buildProblem(setting, spec.agents);
  EXPECT_EQ(one.instance.size(), 1u);
  EXPECT_EQ(two.instance.size(), 2u);
  EXPECT_EQ(&one.instance.roadmap(0), &two.instance.roadmap(1));
  const auto& cell = spec.agents[1].start;
  EXPECT_EQ(two.instance.agents[1].start, setting->grid->cellVertex(int(cell[0]), int(cell[1])));
}

TEST_F(ProblemModel, AStartInCollisionNamesTheRobot) {
  ProblemSpec spec = warehouseSpec();
  spec.workspace.meshes.clear();
  spec.agents[1].start = {0.05, 5, 0};  // the car overlaps the wall
  try {
    buildSetting(spec);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "robot car: start collides with an obstacle or lies outside the workspace");
  }
  // Read from a file, the error names the file and the robot's line.
  std::string text = warehouseYaml();
  text.replace(text.find("[2.5, 3.65, 0]"), 14, "[0.05, 5, 0]");
  const std::string file = write("pair.yaml", text);
  try {
    buildProblem(parseProblemFile(file));
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find(file + ":7: robot car: start collides"), 0u) << e.what();
  }
}

TEST_F(ProblemModel, AnUnreachableGoalNamesTheAgent) {
  // A wall splits a 5x1 corridor: no roadmap joins its ends.
  const std::string map_file = write("split.map", "type octile\nheight 1\nwidth 5\nmap\n..@..\n");
  const std::string scen_file =
      write("split.scen", "version 1\n0\tsplit.map\t5\t1\t0\t0\t4\t0\t4\n");
  try {
    buildProblem(movingAiSpec(map_file, scen_file, 1, GridSettings{}));
    ADD_FAILURE() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(std::string(e.what()), scen_file + ":2: agent 0: goal is unreachable from the start");
  }
  // A lattice over the same split, for a URDF robot filled in code.
  ProblemSpec spec;
  spec.workspace.map_file = map_file;
  spec.rotation = false;
  spec.roadmap.kind = RoadmapKind::Lattice;
  spec.roadmap.origin = std::array<double, 2>{0.5, 0.5};
  spec.agents.push_back(robot("d", "disc.urdf", {0.5, 0.5}, {4.5, 0.5}));
  try {
    buildProblem(spec);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find("robot d: the roadmap does not connect its start to its "
                                         "goal"),
              0u)
        << e.what();
  }
}

TEST_F(ProblemModel, RobotsThatDoNotFitTheRoadmapKindAreErrors) {
  ProblemSpec spec = warehouseSpec();
  spec.agents[0].robot.urdf.clear();  // a square footprint on a PRM
  EXPECT_THROW(buildSetting(spec), InputError);
  // Agents whose model is not a type of the setting.
  const auto setting = buildSetting(warehouseSpec());
  AgentSpec stranger = robot("wedge", "mesh_robot.urdf", {1, 1, 0}, {9, 9, 0});
  try {
    buildProblem(setting, {stranger});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("robot wedge"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mrmp
