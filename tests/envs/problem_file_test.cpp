#include "mrmp/envs/problem_file.hpp"

#include <gtest/gtest.h>

#include "mrmp/envs/movingai.hpp"
#include "mrmp/envs/problem.hpp"
#include "mrmp/error.hpp"
#include "mrmp/roadmaps/hybrid_grid_roadmap.hpp"
#include "mrmp/roadmaps/ompl_lattice_roadmap.hpp"
#include "mrmp/solvers/solver_registry.hpp"
#include "problem_fixture.hpp"
#include "test_support.hpp"

namespace mrmp {
namespace {

namespace fs = std::filesystem;

const fs::path kRoot = MRMP_SOURCE_DIR;

class ProblemFile : public testing::ScratchFolderTest {
 protected:
  // Writes `text` as the test's problem file; its path.
  std::string write(const std::string& text) {
    return ScratchFolderTest::write("problem.yaml", text);
  }
  // Loading `text` throws a ParseError naming the file and `line` whose message contains
  // `needle`.
  void expectParseError(const std::string& text, int line, const std::string& needle,
                        const BuildOptions& options = {}) {
    try {
      loadProblemFile(write(text), options);
      ADD_FAILURE() << "no error for: " << needle;
    } catch (const ParseError& e) {
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("problem.yaml"), std::string::npos) << e.what();
    }
  }
  // Loading `text` throws an E (an InputError, a BudgetError...) whose message contains
  // `needle`.
  template <class E>
  void expectError(const std::string& text, const std::string& needle,
                   const BuildOptions& options = {}) {
    try {
      loadProblemFile(write(text), options);
      ADD_FAILURE() << "no error for: " << needle;
    } catch (const E& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  }
  // Loading `text` throws a BudgetError whose message contains `needle`.
  void expectOverBudget(const std::string& text, const std::string& needle,
                        const BuildOptions& options = {}) {
    expectError<BudgetError>(text, needle, options);
  }
};

std::string robot(const std::string& name, const std::string& urdf, const std::string& start,
                  const std::string& goal) {
  return "  - {name: " + name + ", urdf: " + (kRoot / "robots/models" / urdf).string() +
         ", start: " + start + ", goal: " + goal + "}\n";
}

// A small mixed team on PRMs in the bundled warehouse: discs, a car and the mesh robot.
std::string warehouse(int vertices, const std::string& edge_check) {
  return "workspace:\n  meshes: [{file: " + (kRoot / "envs/data/warehouse.obj").string() +
         "}]\n  bounds: [0, 0, 10, 10]\nrobots:\n" +
         robot("disc-a", "disc.urdf", "[1, 1, 0]", "[9, 9, 0]") +
         robot("disc-b", "disc.urdf", "[9, 9, 0]", "[1, 1, 0]") +
         robot("car", "car.urdf", "[2.5, 3.65, 0]", "[7.5, 6.35, 3.14]") +
         robot("wedge", "mesh_robot.urdf", "[7.5, 3.65, 3.14]", "[2.5, 6.35, 0]") +
         "roadmap: {kind: prm, vertices: " + std::to_string(vertices) +
         ", k: 8, max_edge_length: 2.0, seed: 7}\nedge_check: " + edge_check + "\n";
}

TEST_F(ProblemFile, MixedUrdfTeamOnPrmsIsSolvedByEverySolverWithoutSweptCollisions) {
  const Problem p = loadProblemFile(write(warehouse(120, "swept")));
  EXPECT_EQ(p.instance.size(), 4u);
  EXPECT_EQ(p.setting->types.size(), 3u);
  EXPECT_EQ(p.edge_check, EdgeCheck::Swept);
  EXPECT_FALSE(p.instance.roadmap(2).unitDurations() && p.instance.roadmap(0).unitDurations());
  for (const auto& name : solverNames()) {
    SCOPED_TRACE(name);
    testing::expectSolvedAndValid(p, name, EdgeCheck::Swept);
  }
}

TEST_F(ProblemFile, RoadmapsAreDeterministicForASeed) {
  const std::string file = write(warehouse(120, "midpoint"));
  const Problem a = loadProblemFile(file);
  const Problem b = loadProblemFile(file);
  for (AgentId i = 0; i < a.instance.size(); ++i) {
    const Roadmap& x = a.instance.roadmap(i);
    const Roadmap& y = b.instance.roadmap(i);
    ASSERT_EQ(x.numVertices(), y.numVertices());
    ASSERT_EQ(x.numEdges(), y.numEdges());
    for (VertexId v = 0; v < x.numVertices(); ++v) {
      for (int d = 0; d < x.dimension(); ++d) ASSERT_EQ(x.config(v)[d], y.config(v)[d]);
    }
    for (EdgeId e = 0; e < x.numEdges(); ++e) {
      ASSERT_EQ(x.target(e), y.target(e));
      ASSERT_EQ(x.duration(e), y.duration(e));
    }
  }
}

TEST_F(ProblemFile, ErrorsNameFileLineAndRobot) {
  const std::string ws = "workspace: {bounds: [0, 0, 6, 6]}\n";
  const std::string disc = robot("d", "disc.urdf", "[1, 1, 0]", "[5, 5, 0]");
  expectParseError(ws + "robots:\n" + disc + "roadmap: {kind: prm}\ncolour: blue\n", 5, "colour");
  expectParseError(ws + "robots:\n" + disc + "roadmap: {kind: rrt}\n", 4, "roadmap.kind");
  expectParseError(ws + "robots:\n" + disc + "roadmap: {kind: lattice}\n", 4, "rotation: false");
  expectParseError(ws + "robots:\n  - {name: x, urdf: nowhere.urdf, start: [1, 1], goal: [2, 2]}\n"
                        "roadmap: {kind: prm}\n",
                   3, "no such file");
  expectParseError(ws + "robots: [\n", 3, "malformed YAML");  // found at the end of the file
  expectParseError(ws + "robots:\n" + disc + "roadmap: {kind: prm, vertices: many}\n", 4,
                   "roadmap.vertices");
  const std::string prm = "roadmap: {kind: prm, vertices: 60, seed: 2}\n";
  expectError<InputError>(
      ws + "robots:\n" + robot("d", "disc.urdf", "[0.1, 1, 0]", "[5, 5, 0]") + prm,
      "robot d: start collides");
  expectError<InputError>(
      ws + "robots:\n" + disc + robot("e", "disc.urdf", "[1.2, 1, 0]", "[4, 4, 0]") + prm,
      "robots d and e collide at their starts");
  // A wall splits the room: the roadmap cannot join start and goal.
  const std::string walled = "workspace:\n  map: " + (kRoot / "tests/data/twocells.map").string() +
                             "\nrobots:\n" + robot("d", "disc.urdf", "[0.5, 0.5]", "[0.5, 2.5]") +
                             "rotation: false\nroadmap: {kind: lattice, spacing: 1.0, origin: "
                             "[0.5, 0.5]}\n";
  EXPECT_NO_THROW(loadProblemFile(write(walled)));  // joined through the passage at (2, 1)
}

// yaml-cpp keeps both entries of a repeated key and answers lookups with the first: the second
// value would be dropped without a word.
TEST_F(ProblemFile, RepeatedKeysAndRobotNamesAreErrorsAtTheSecondOne) {
  const std::string ws = "workspace: {bounds: [0, 0, 6, 6]}\n";
  const std::string disc = robot("d", "disc.urdf", "[1, 1, 0]", "[5, 5, 0]");
  const std::string prm = "roadmap: {kind: prm, vertices: 60}\n";
  expectParseError(ws + "robots:\n" + disc + prm + "edge_check: swept\nedge_check: midpoint\n", 6,
                   "duplicate key 'edge_check' in the problem (first on line 5)");
  expectParseError(ws + "robots:\n" + disc + "roadmap:\n  kind: prm\n  vertices: 60\n  k: 4\n" +
                       "  vertices: 80\n",
                   8, "duplicate key 'vertices' in roadmap (first on line 6)");
  const std::string urdf = (kRoot / "robots/models/disc.urdf").string();
  expectParseError(ws + "robots:\n  - name: d\n    urdf: " + urdf +
                       "\n    start: [1, 1, 0]\n    goal: [5, 5, 0]\n    start: [2, 2, 0]\n" + prm,
                   7, "duplicate key 'start' in robots[0] (first on line 5)");
  expectParseError(
      "workspace:\n  bounds: [0, 0, 6, 6]\n  bounds: [0, 0, 9, 9]\nrobots:\n" + disc + prm, 3,
      "duplicate key 'bounds' in workspace (first on line 2)");
  expectParseError(
      ws + "robots:\n" + disc + robot("d", "disc.urdf", "[5, 1, 0]", "[1, 5, 0]") + prm, 4,
      "robot name 'd' is used twice (first on line 3)");
  // Unnamed robots are robot0, robot1...: a given name may not take one of those.
  expectParseError(ws + "robots:\n  - {urdf: " + urdf + ", start: [1, 1, 0], goal: [5, 5, 0]}\n" +
                       robot("robot0", "disc.urdf", "[5, 1, 0]", "[1, 5, 0]") + prm,
                   4, "robot name 'robot0' is used twice");
}

TEST_F(ProblemFile, AbsurdRoadmapValuesAreErrorsAtTheirLine) {
  const std::string ws = "workspace: {bounds: [0, 0, 6, 6]}\n";
  const std::string disc = robot("d", "disc.urdf", "[1, 1, 0]", "[5, 5, 0]");
  expectParseError(ws + "robots:\n" + disc + "roadmap:\n  kind: prm\n  vertices: 0\n", 6,
                   "roadmap.vertices must be positive");
  expectParseError(ws + "robots:\n" + disc + "roadmap:\n  kind: prm\n  k: 0\n", 6,
                   "roadmap.k must be positive");
  expectParseError(ws + "robots:\n" + disc + "roadmap:\n  kind: prm\n  k: 4294967296\n", 6,
                   "roadmap.k is too large");  // was truncated to 0
  expectParseError(ws + "robots:\n" + disc + "roadmap:\n  kind: prmstar\n  k: 5\n", 6,
                   "roadmap.k is for prm roadmaps");
  const std::string flat = ws + "rotation: false\nrobots:\n" +
                           robot("d", "disc.urdf", "[1, 1]", "[5, 5]") +
                           "roadmap:\n  kind: lattice\n";
  expectParseError(flat + "  spacing: .nan\n", 7, "roadmap.spacing must be finite");
  expectParseError(flat + "  spacing: -1\n", 7, "roadmap.spacing must be positive");
  expectParseError(flat + "  origin: [7, 0]\n", 7, "roadmap.origin lies beyond the workspace");
}

// Sizes are predicted from the file and checked before any roadmap or table is built.
TEST_F(ProblemFile, RoadmapsOverTheBudgetAreErrorsBeforeBuilding) {
  const std::string ws = "workspace: {bounds: [0, 0, 10, 10]}\n";
  const std::string disc = robot("d", "disc.urdf", "[1, 1, 0]", "[9, 9, 0]");
  expectOverBudget(ws + "robots:\n" + disc + "roadmap:\n  kind: prm\n  vertices: 1000000000\n",
                   "problem.yaml:6: roadmap.vertices 1,000,000,000 is over the budget of "
                   "20,000,000 roadmap vertices");
  expectOverBudget(
      ws + "robots:\n" + disc + "roadmap:\n  kind: prm\n  vertices: 1000000\n" + "  k: 500\n",
      "problem.yaml:7: roadmap.vertices 1,000,000 with k 500 give about "
      "500,000,000 roadmap edges, over the budget of 200,000,000");
  // One roadmap per robot type.
  expectOverBudget(ws + "robots:\n" + disc + robot("c", "car.urdf", "[5, 5, 0]", "[2, 8, 0]") +
                       "roadmap: {kind: prm, vertices: 12000000, k: 1}\n",
                   "problem.yaml:5: roadmap.vertices 12,000,000 for 2 robot types (one roadmap "
                   "each) is 24,000,000 roadmap vertices, over the budget of 20,000,000");
  BuildOptions small;
  small.budget = BuildBudget::forVertices(100);
  expectOverBudget(ws + "robots:\n" + disc + "roadmap: {kind: prmstar, vertices: 101}\n",
                   "roadmap.vertices 101 is over the budget of 100", small);
  const std::string flat = ws + "rotation: false\nrobots:\n" +
                           robot("d", "disc.urdf", "[1, 1]", "[9, 9]") +
                           "roadmap:\n  kind: lattice\n";
  expectOverBudget(flat + "  spacing: 1e-9\n",
                   "problem.yaml:7: roadmap.spacing 1e-9 gives more than");  // 1e20 points
  expectOverBudget(flat + "  spacing: 0.5\n",
                   "roadmap.spacing 0.5 gives about 441 lattice points, over the budget of 100",
                   small);
}

// A PRM within the budget whose slow edges give the conflict tables too many places.
TEST_F(ProblemFile, ConflictTablesOverTheBudgetAreErrorsBeforeBuildingThem) {
  const std::string text = "workspace: {bounds: [0, 0, 10, 10]}\nrobots:\n" +
                           robot("d", "disc.urdf", "[1, 1, 0]", "[9, 9, 0]") +
                           "roadmap: {kind: prm, vertices: 100, k: 10, speed: 0.01}\n";
  BuildOptions small;
  small.budget = BuildBudget::forVertices(20000);
  expectOverBudget(text, "problem.yaml: conflict tables: ", small);
  expectOverBudget(text,
                   "places (vertices and edge timesteps of the roadmap), over the budget of "
                   "20,000",
                   small);
}

// The lattice roadmap built through OMPL's state validity (FCL footprint checks through the
// geometry module) equals the hybrid grid roadmap for the study's square robot.
TEST(OmplLattice, EqualsTheHybridGridRoadmapOnABundledMap) {
  const GridMap map = loadMovingAiMap((testing::dataDir() / "blocked.map").string());
  const Workspace ws = gridWorkspace(map);
  const RobotBody square = RobotBody::square();
  const StateValidity valid = [&](const double* c) {
    return !ws.obstacles->collides(square.obstacleBody(), Pose2{c[0], c[1], 0});
  };
  for (int r : {1, 2, 4}) {
    SCOPED_TRACE("r=" + std::to_string(r));
    LatticeRoadmapParams lp;
    lp.points_x = (map.width() - 1) * r + 1;
    lp.points_y = (map.height() - 1) * r + 1;
    lp.origin_x = lp.origin_y = 0.5;
    lp.spacing = 1.0 / r;
    const Roadmap ompl = buildOmplLatticeRoadmap(lp, valid, nullptr);
    HybridGridParams hp;
    hp.resolution = r;
    const HybridGridRoadmap hybrid = buildHybridGridRoadmap(map, hp);
    const Roadmap& grid = *hybrid.roadmap;
    ASSERT_EQ(ompl.numVertices(), grid.numVertices());
    ASSERT_EQ(ompl.numEdges(), grid.numEdges());
    for (VertexId v = 0; v < grid.numVertices(); ++v) {
      ASSERT_EQ(ompl.latticeX(v), grid.latticeX(v));
      ASSERT_EQ(ompl.latticeY(v), grid.latticeY(v));
    }
    for (EdgeId e = 0; e < grid.numEdges(); ++e) ASSERT_EQ(ompl.target(e), grid.target(e));
  }
}

TEST(ProblemFiles, BundledExamplesLoad) {
  for (const char* name : {"open-lattice.yaml"}) {
    const Problem p = loadProblemFile((kRoot / "examples/problems" / name).string());
    EXPECT_GT(p.instance.size(), 0u) << name;
  }
}

}  // namespace
}  // namespace mrmp
