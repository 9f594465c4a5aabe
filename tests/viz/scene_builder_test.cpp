// Scenes of problems and plans: tracks, keyframes, poses and the errors of plans that do not fit.

#include "mrmp/viz/scene_builder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "mrmp/error.hpp"
#include "test_support.hpp"

namespace mrmp::viz {
namespace {

Problem corridor() {
  return loadMovingAiProblem((testing::dataDir() / "corridor-1x6.map").string(),
                             (testing::dataDir() / "swap.scen").string(), 2, GridSettings{});
}

Path walk(std::initializer_list<VertexId> vertices) {
  Path p;
  Timestep t = 0;
  for (VertexId v : vertices) p.push_back({v, t++});
  return p;
}

Scene scene(const Problem& p, const Solution& plan) {
  SceneInput in = sceneInput(p);
  in.solution = &plan;
  return buildScene(in);
}

// The InputError message buildScene throws for `plan`.
std::string error(const Solution& plan) {
  const Problem p = corridor();
  try {
    scene(p, plan);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(BuildScene, TracksWithWaitsCompressedToTheirEnds) {
  const Problem p = corridor();
  const Solution plan = {walk({0, 1, 1, 1, 1, 2, 3, 4, 5}), walk({5, 4, 3, 2, 1, 0})};
  const Scene s = scene(p, plan);
  ASSERT_EQ(s.agents.size(), 2u);
  EXPECT_EQ(s.horizon, 8);
  EXPECT_EQ(s.agents[0].name, "agent 0");
  EXPECT_EQ(s.agents[0].keys.size(), 7u);  // the waits at vertex 1 from 1 to 4: two keyframes
  EXPECT_EQ(s.agents[0].keys[2].time, 4);
  EXPECT_EQ(s.configs.size(), 6u);  // shared: both agents visit the same six vertices
  EXPECT_DOUBLE_EQ(poseAt(s, s.agents[0], 0.5).x, 1.0);
  EXPECT_DOUBLE_EQ(poseAt(s, s.agents[0], 3.0).x, 1.5);
  EXPECT_DOUBLE_EQ(poseAt(s, s.agents[0], 4.25).x, 1.75);
  EXPECT_DOUBLE_EQ(poseAt(s, s.agents[1], 7.0).x, 0.5);  // stays at its goal
  EXPECT_DOUBLE_EQ(poseAt(s, s.agents[0], -1.0).x, 0.5);
  EXPECT_DOUBLE_EQ(s.configs[s.agents[1].goal].x, 0.5);
  ASSERT_EQ(s.footprints.size(), 1u);
  EXPECT_EQ(s.footprints[0].outline.size(), 4u);
  ASSERT_EQ(s.roadmaps.size(), 1u);
  EXPECT_EQ(s.roadmaps[0].edges, 5u);
  // Agent 0 waits at cell 1 while agent 1 walks through it.
  ASSERT_FALSE(s.conflicts.empty());
  EXPECT_EQ(describe(s, s.conflicts[0]), "agent 0 and agent 1 collide at time 4 at (1.5, 0.5)");
}

TEST(BuildScene, RoadmapsOnlyWithoutAPlan) {
  const Problem p = corridor();
  const Scene s = buildScene(sceneInput(p));
  EXPECT_TRUE(s.agents.empty());
  EXPECT_EQ(s.roadmaps.at(0).segment_ends.size(), 2u);
  SceneInput big = sceneInput(p);
  big.max_roadmap_edges = 4;
  const Scene undrawn = buildScene(big);
  EXPECT_TRUE(undrawn.roadmaps.at(0).segment_ends.empty());
  EXPECT_EQ(undrawn.roadmaps.at(0).edges, 5u);
  EXPECT_DOUBLE_EQ(undrawn.roadmaps.at(0).spacing, 1.0);
}

TEST(BuildScene, PlansThatDoNotFitNameTheAgent) {
  const Path ok0 = walk({0, 1, 2, 3, 4, 5});
  const Path ok1 = walk({5, 4, 3, 2, 1, 0});
  EXPECT_EQ(error({ok0}), "the plan has 1 agents, the problem 2");
  EXPECT_EQ(error({ok0, walk({4, 3, 2, 1, 0})}),
            "agent 1 starts at vertex 4, not at its start (vertex 5)");
  EXPECT_EQ(error({walk({0, 1, 2, 3, 4}), ok1}),
            "agent 0 ends at vertex 4, not at its goal (vertex 5)");
  EXPECT_EQ(error({walk({0, 1, 3, 4, 5}), ok1}),
            "agent 0 at time 1: moves from vertex 1 to vertex 3, which is not an edge of its "
            "roadmap");
  EXPECT_EQ(error({Path{{0, 0}, {0, 2}, {1, 3}, {2, 4}, {3, 5}, {4, 6}, {5, 7}}, ok1}),
            "agent 0 at time 0: waits 2 timesteps in one step");
  EXPECT_EQ(error({Path{{0, 0}, {1, 2}, {2, 3}, {3, 4}, {4, 5}, {5, 6}}, ok1}),
            "agent 0 at time 0: traverses an edge of duration 1 in 2 timesteps");
  EXPECT_EQ(error({ok0, walk({5, 4, 3, 2, 1, 9})}),
            "agent 1 at time 5: vertex 9 is not on its roadmap of 6 vertices");
  EXPECT_EQ(error({ok0, Path{}}), "agent 1 has no steps");
  EXPECT_EQ(error({ok0, Path{{5, 1}}}), "agent 1's path does not start at time 0");
}

TEST(PoseAt, TurnsAlongTheShorterArc) {
  Scene s;
  s.configs = {{0, 0, 3.0}, {2, 0, -3.0}};
  AgentTrack a;
  a.keys = {{0, 0}, {1, 4}};
  const Pose mid = poseAt(s, a, 2.0);
  EXPECT_DOUBLE_EQ(mid.x, 1.0);
  EXPECT_NEAR(std::abs(mid.yaw), 3.14159265358979, 1e-9);  // through pi, not through 0
  EXPECT_NEAR(poseAt(s, a, 1.0).yaw, 3.0 + (2 * 3.14159265358979 - 6.0) / 4, 1e-9);
}

TEST(SceneInput, RobotTypesOutlinesAndMeshObstacles) {
  const auto dir = std::filesystem::temp_directory_path() / "mrmp_viz_scene_builder_test";
  std::filesystem::create_directories(dir);
  const auto models = std::filesystem::path(MRMP_SOURCE_DIR) / "robots" / "models";
  const std::string file = (dir / "p.yaml").string();
  std::ofstream(file) << "name: two-kinds\nworkspace:\n  meshes:\n    - {file: "
                      << (testing::dataDir() / "wall.obj").string()
                      << "}\n  bounds: [0, 0, 6, 3]\nrobots:\n"
                      << "  - {name: a, urdf: " << (models / "car.urdf").string()
                      << ", start: [1, 0.5, 0], goal: [5, 2.5, 1.57]}\n"
                      << "  - {name: b, urdf: " << (models / "disc.urdf").string()
                      << ", start: [5, 0.5, 0], goal: [1, 2.5, 0]}\n"
                      << "rotation: true\nroadmap: {kind: prm, vertices: 20, k: 5, seed: 3}\n";
  const Problem problem = loadProblemFile(file);
  const SceneInput in = sceneInput(problem);
  EXPECT_EQ(in.title, "two-kinds");
  EXPECT_TRUE(in.frame.y_up);
  EXPECT_EQ(in.types.size(), 2u);
  EXPECT_EQ(in.agent_types, (std::vector<std::uint32_t>{0, 1}));
  EXPECT_EQ(in.obstacles.polygons.size(), 1u);
  const Scene s = buildScene(in);
  ASSERT_EQ(s.footprints.size(), 2u);
  EXPECT_EQ(s.footprints[0].outline.size(), 4u);   // the car
  EXPECT_GE(s.footprints[1].outline.size(), 48u);  // the disc
  EXPECT_EQ(s.roadmaps.size(), 2u);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace mrmp::viz
