// generateProblem: the same seed gives the same bytes; every start and goal is collision-free and
// pairwise separated (checked here with our own bodies and obstacle sets); the file says what
// the result says (tests/cli/generate_test.cpp loads and solves generated files); a crowded
// workspace is a quick one-line error; bad parameters are InputErrors.

#include "mrmp/envs/problem_generator.hpp"

#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>

#include "mrmp/envs/mesh_workspace.hpp"
#include "mrmp/envs/movingai.hpp"
#include "mrmp/envs/robot_body.hpp"
#include "mrmp/error.hpp"
#include "mrmp/robots/urdf_robot.hpp"

namespace mrmp {
namespace {

namespace fs = std::filesystem;

const fs::path kRoot = MRMP_SOURCE_DIR;

std::string model(const std::string& name) {
  return (kRoot / "robots" / "models" / (name + ".urdf")).string();
}
std::string warehouse() { return (kRoot / "envs" / "data" / "warehouse.obj").string(); }

WorkspaceBounds tenByTen() {
  WorkspaceBounds b;
  b.max_x = 10;
  b.max_y = 10;
  return b;
}

class ProblemGeneratorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("mrmp_problem_generator_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;
};

ProblemGenParams mixedWarehouse(int count, std::uint64_t seed) {
  ProblemGenParams p;
  p.workspace = warehouse();
  p.bounds = tenByTen();
  p.robots = {model("disc"), model("car"), model("square")};
  p.count = count;
  p.seed = seed;
  p.vertices = 60;
  p.coarse_step = 0.4;  // a quicker connectivity grid than the default 10 / 64
  return p;
}

// Our own check of a generated team: each robot's body from its URDF, the workspace rebuilt,
// every start and goal tested against the obstacles, the bounds and every other start (goal).
void expectFreeAndSeparated(const GeneratedProblem& g, const Workspace& ws) {
  const ConfigSpace space = g.rotation ? ConfigSpace::SE2 : ConfigSpace::R2;
  std::map<std::string, std::shared_ptr<const RobotBody>> bodies;
  for (const GeneratedRobot& r : g.robots) {
    if (!bodies.count(r.urdf)) {
      RobotModel m = loadUrdf(r.urdf);
      bodies[r.urdf] = std::make_shared<const RobotBody>(m.name, std::move(m.shapes), space);
    }
  }
  for (std::size_t i = 0; i < g.robots.size(); ++i) {
    const GeneratedRobot& r = g.robots[i];
    const RobotBody& b = *bodies[r.urdf];
    ASSERT_EQ(r.start.size(), g.rotation ? 3u : 2u) << r.name;
    ASSERT_EQ(r.goal.size(), r.start.size()) << r.name;
    for (const auto* c : {&r.start, &r.goal}) {
      EXPECT_GE((*c)[0], ws.min_x) << r.name;
      EXPECT_LE((*c)[0], ws.max_x) << r.name;
      EXPECT_GE((*c)[1], ws.min_y) << r.name;
      EXPECT_LE((*c)[1], ws.max_y) << r.name;
      EXPECT_FALSE(ws.obstacles->collides(b.obstacleBody(), b.pose(c->data()))) << r.name;
    }
    EXPECT_FALSE(r.start[0] == r.goal[0] && r.start[1] == r.goal[1]) << r.name;
    for (std::size_t j = 0; j < i; ++j) {
      const GeneratedRobot& o = g.robots[j];
      const RobotBody& ob = *bodies[o.urdf];
      EXPECT_FALSE(
          collide(b.robotBody(), b.pose(r.start.data()), ob.robotBody(), ob.pose(o.start.data())))
          << r.name << " and " << o.name << " at their starts";
      EXPECT_FALSE(
          collide(b.robotBody(), b.pose(r.goal.data()), ob.robotBody(), ob.pose(o.goal.data())))
          << r.name << " and " << o.name << " at their goals";
    }
  }
}

// The file's robots are the result's, number for number.
void expectFileMatches(const GeneratedProblem& g, const std::string& file) {
  const YAML::Node doc = YAML::LoadFile(file);
  ASSERT_EQ(doc["robots"].size(), g.robots.size());
  for (std::size_t i = 0; i < g.robots.size(); ++i) {
    const YAML::Node r = doc["robots"][i];
    EXPECT_EQ(r["name"].as<std::string>(), g.robots[i].name);
    EXPECT_EQ(r["start"].as<std::vector<double>>(), g.robots[i].start) << g.robots[i].name;
    EXPECT_EQ(r["goal"].as<std::vector<double>>(), g.robots[i].goal) << g.robots[i].name;
    EXPECT_EQ(fs::weakly_canonical(fs::path(file).parent_path() / r["urdf"].as<std::string>()),
              fs::weakly_canonical(g.robots[i].urdf));
  }
  EXPECT_EQ(doc["rotation"].as<bool>(), g.rotation);
}

TEST_F(ProblemGeneratorTest, SameSeedSameBytesOtherSeedOtherTeam) {
  const std::string out = path("w.yaml");
  const GeneratedProblem a = generateProblem(mixedWarehouse(8, 3), out);
  const GeneratedProblem b = generateProblem(mixedWarehouse(8, 3), out);
  EXPECT_EQ(a.yaml, b.yaml);
  const GeneratedProblem c = generateProblem(mixedWarehouse(8, 4), out);
  EXPECT_NE(a.yaml, c.yaml);
  saveGeneratedProblem(a, out);
  std::ifstream in(out, std::ios::binary);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), a.yaml);
}

TEST_F(ProblemGeneratorTest, MixedTeamIsFreeSeparatedAndRoundRobin) {
  const ProblemGenParams p = mixedWarehouse(15, 11);
  const GeneratedProblem g = generateProblem(p, path("w.yaml"));
  ASSERT_EQ(g.robots.size(), 15u);
  EXPECT_TRUE(g.rotation);
  for (std::size_t i = 0; i < g.robots.size(); ++i) {
    EXPECT_EQ(g.robots[i].urdf, p.robots[i % 3]);
    EXPECT_EQ(g.robots[i].name,
              fs::path(p.robots[i % 3]).stem().string() + "-" + std::to_string(i));
  }
  expectFreeAndSeparated(g, meshWorkspace({MeshObstacle{warehouse()}}, tenByTen()));
  saveGeneratedProblem(g, path("w.yaml"));
  expectFileMatches(g, path("w.yaml"));
}

TEST_F(ProblemGeneratorTest, PathsAreRelativeToTheFilesFolder) {
  fs::create_directories(dir_ / "sub" / "deeper");
  const std::string out = path("sub/deeper/team.yaml");
  ProblemGenParams p = mixedWarehouse(4, 5);
  p.vertices = 40;
  const GeneratedProblem g = generateProblem(p, out);
  saveGeneratedProblem(g, out);
  EXPECT_EQ(g.yaml.find(": \"/"), std::string::npos) << "paths are relative:\n" << g.yaml;
  expectFileMatches(g, out);
  const YAML::Node doc = YAML::LoadFile(out);
  EXPECT_EQ(doc["name"].as<std::string>(), "warehouse-4");
  EXPECT_EQ(fs::weakly_canonical(fs::path(out).parent_path() /
                                 doc["workspace"]["meshes"][0]["file"].as<std::string>()),
            fs::weakly_canonical(warehouse()));
  EXPECT_EQ(doc["workspace"]["bounds"].as<std::vector<double>>(),
            (std::vector<double>{0, 0, 10, 10}));
  EXPECT_EQ(doc["roadmap"]["kind"].as<std::string>(), "prm");
  EXPECT_EQ(doc["roadmap"]["vertices"].as<int>(), 40);
  EXPECT_EQ(doc["roadmap"]["seed"].as<int>(), 5);
  EXPECT_EQ(doc["edge_check"].as<std::string>(), "midpoint");
}

TEST_F(ProblemGeneratorTest, GridMapLatticeTeamIsOnTheLattice) {
  // Two rooms joined by one gap (the CLI test solves such a team, so the loader's lattice
  // connects every robot).
  std::ofstream(path("rooms.map")) << "type octile\nheight 6\nwidth 9\nmap\n"
                                      "....@....\n"
                                      "....@....\n"
                                      ".........\n"
                                      "....@....\n"
                                      "....@....\n"
                                      "....@....\n";
  ProblemGenParams p;
  p.workspace = path("rooms.map");
  p.robots = {model("square"), model("disc")};
  p.count = 6;
  p.seed = 2;
  p.roadmap = "lattice";
  p.spacing = 0.5;
  const GeneratedProblem g = generateProblem(p, path("rooms.yaml"));
  EXPECT_FALSE(g.rotation);
  expectFreeAndSeparated(g, gridWorkspace(loadMovingAiMap(path("rooms.map"))));
  for (const GeneratedRobot& r : g.robots) {
    for (const auto* c : {&r.start, &r.goal}) {
      EXPECT_DOUBLE_EQ(std::fmod((*c)[0] - 0.5, 0.5), 0.0) << r.name << " on the lattice";
      EXPECT_DOUBLE_EQ(std::fmod((*c)[1] - 0.5, 0.5), 0.0) << r.name << " on the lattice";
    }
  }
  saveGeneratedProblem(g, path("rooms.yaml"));
  expectFileMatches(g, path("rooms.yaml"));
  const YAML::Node doc = YAML::LoadFile(path("rooms.yaml"));
  EXPECT_EQ(doc["workspace"]["map"].as<std::string>(), "rooms.map");
  EXPECT_EQ(doc["roadmap"]["kind"].as<std::string>(), "lattice");
  EXPECT_EQ(doc["roadmap"]["origin"].as<std::vector<double>>(), (std::vector<double>{0.5, 0.5}));
}

TEST_F(ProblemGeneratorTest, ConnectivityKeepsEachRobotInItsRoom) {
  // Two rooms with no way between them: with the check every robot stays in its start's room;
  // without it (same seed) some robot's goal lies in the other room.
  std::ofstream(path("split.map")) << "type octile\nheight 4\nwidth 9\nmap\n"
                                      "....@....\n"
                                      "....@....\n"
                                      "....@....\n"
                                      "....@....\n";
  ProblemGenParams p;
  p.workspace = path("split.map");
  p.robots = {model("square")};
  p.count = 8;
  p.seed = 1;
  const auto side = [](const std::vector<double>& c) { return c[0] < 4.0; };
  const GeneratedProblem g = generateProblem(p, path("split.yaml"));
  for (const GeneratedRobot& r : g.robots) EXPECT_EQ(side(r.start), side(r.goal)) << r.name;
  p.connected = false;
  const GeneratedProblem loose = generateProblem(p, path("split.yaml"));
  int crossing = 0;
  for (const GeneratedRobot& r : loose.robots) crossing += side(r.start) != side(r.goal);
  EXPECT_GT(crossing, 0);
}

TEST_F(ProblemGeneratorTest, CrowdedWorkspaceIsAQuickErrorNamingHowManyFit) {
  ProblemGenParams p;
  p.workspace = warehouse();
  WorkspaceBounds small;
  small.max_x = 2;
  small.max_y = 2;  // free of shelves: room for a few discs of radius 0.25 only
  p.bounds = small;
  p.robots = {model("disc")};
  p.count = 100;
  p.vertices = 400;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    generateProblem(p, path("crowded.yaml"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("too crowded: placed "), std::string::npos) << what;
    EXPECT_NE(what.find(" of 100 robots"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 30.0);
}

TEST_F(ProblemGeneratorTest, BadParametersAreInputErrors) {
  const auto expectError = [&](ProblemGenParams p, const std::string& needle) {
    try {
      generateProblem(p, path("x.yaml"));
      ADD_FAILURE() << "no error for " << needle;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  ProblemGenParams p = mixedWarehouse(4, 1);
  p.bounds.reset();
  expectError(p, "needs bounds");
  p = mixedWarehouse(4, 1);
  p.workspace = (kRoot / "tests" / "data" / "open-4x4.map").string();
  expectError(p, "bounds come from the map");
  p = mixedWarehouse(4, 1);
  p.roadmap = "lattice";
  p.rotation = true;
  expectError(p, "rotation must be off");
  p = mixedWarehouse(4, 1);
  p.roadmap = "rrt";
  expectError(p, "prm, prmstar or lattice");
  p = mixedWarehouse(7, 1);
  p.vertices = 5;  // 3 discs: 6 starts and goals
  expectError(p, "5 roadmap vertices cannot hold the 6 starts and goals of robot type disc");
  p = mixedWarehouse(0, 1);
  expectError(p, "at least 1 robot");
  p = mixedWarehouse(4, 1);
  p.robots.clear();
  expectError(p, "no robot types");
  p = mixedWarehouse(4, 1);
  p.workspace = path("missing.obj");
  EXPECT_THROW(generateProblem(p, path("x.yaml")), ParseError);
}

}  // namespace
}  // namespace mrmp
