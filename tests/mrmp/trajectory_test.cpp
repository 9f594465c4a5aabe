#include "mrmp/trajectory.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>

namespace mrmp {
namespace {

// Three vertices on the x axis at 0, 2 and 3: an edge of duration 2 from the first to the
// second, one of duration 1 from the second to the third.
std::shared_ptr<const Roadmap> line() {
  RoadmapBuilder b(ConfigSpace::R2);
  for (const double x : {0.0, 2.0, 3.0}) {
    const double c[2] = {x, 1.0};
    b.addVertex(c);
  }
  b.addEdge(0, 1, 2);
  b.addEdge(1, 2, 1);
  return std::make_shared<const Roadmap>(std::move(b).build());
}

TEST(Trajectory, SamplesStatesMidpointsAndEndsAndStaysAtTheLastVertex) {
  const auto rm = line();
  Instance inst;
  inst.agents.push_back({rm, 0, 1, "a"});
  inst.agents.push_back({rm, 2, 2, "b"});
  const Solution sol = {{{0, 0}, {1, 2}}, {{2, 0}}};
  const std::vector<Trajectory> traj = sampleTrajectories(inst, sol, 3);
  ASSERT_EQ(traj.size(), 2u);
  ASSERT_EQ(traj[0].dim, 2);
  ASSERT_EQ(traj[0].at.size(), 8u);
  // Agent a: along the duration-2 edge over [0, 2], then waiting at x = 2.
  const double at[] = {0, 1, 2, 2}, mid[] = {0.5, 1.5, 2, 2}, end[] = {1, 2, 2, 2};
  for (Timestep t = 0; t <= 3; ++t) {
    SCOPED_TRACE("t=" + std::to_string(t));
    EXPECT_DOUBLE_EQ(traj[0].state(t)[0], at[t]);
    EXPECT_DOUBLE_EQ(traj[0].middle(t)[0], mid[t]);
    EXPECT_DOUBLE_EQ(traj[0].end(t)[0], end[t]);
    EXPECT_DOUBLE_EQ(traj[0].state(t)[1], 1.0);
    // Agent b never moves.
    EXPECT_DOUBLE_EQ(traj[1].state(t)[0], 3.0);
    EXPECT_DOUBLE_EQ(traj[1].middle(t)[0], 3.0);
    EXPECT_DOUBLE_EQ(traj[1].end(t)[0], 3.0);
  }
}

TEST(Trajectory, SamplesTheAgentsThatHaveAPathAndRejectsAMoveAlongANonEdge) {
  const auto rm = line();
  Instance inst;
  inst.agents.push_back({rm, 0, 1, "a"});
  inst.agents.push_back({rm, 2, 2, "b"});
  EXPECT_EQ(sampleTrajectories(inst, {{{0, 0}, {1, 2}}}, 2).size(), 1u);
  EXPECT_THROW(sampleTrajectories(inst, {{{0, 0}, {2, 1}}, {{2, 0}}}, 2), std::invalid_argument);
}

}  // namespace
}  // namespace mrmp
