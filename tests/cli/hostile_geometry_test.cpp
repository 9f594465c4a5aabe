// Problem files whose geometry FCL cannot use (a NaN vertex, coordinates far out, a malformed
// URDF number): `mrmp solve --problem` and `mrmp validate --problem` exit 2 with one line naming
// the file, instead of planning through an obstacle that silently dropped out.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>

#include "cli_fixture.hpp"

namespace mrmp {
namespace {

namespace fs = std::filesystem;

const fs::path kRoot(MRMP_SOURCE_DIR);

// Exactly one line on stderr, naming every part.
void expectOneLineError(const std::string& err, std::initializer_list<std::string> parts) {
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  for (const std::string& part : parts) EXPECT_NE(err.find(part), std::string::npos) << err;
}

// A 6 x 2 room with a wall mesh from the bottom up to y = 1.2 at x = 3 and a disc robot (or
// `urdf`) passing it through the gap above, on a lattice.
std::string problem(const std::string& mesh, const std::string& mesh_extra = "",
                    const std::string& urdf = (kRoot / "robots/models/disc.urdf").string()) {
  return "name: wall\n"
         "workspace:\n"
         "  meshes:\n"
         "    - {file: '" +
         mesh + "'" + mesh_extra +
         "}\n"
         "  bounds: [0, 0, 6, 2]\n"
         "robots:\n"
         "  - {name: r0, urdf: '" +
         urdf +
         "', start: [0.5, 0.5], goal: [5.5, 0.5]}\n"
         "rotation: false\n"
         "roadmap: {kind: lattice, spacing: 0.5, origin: [0.5, 0.5]}\n"
         "edge_check: swept\n";
}

class HostileGeometryCli : public testing::CliTest {
 protected:
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(path(name)) << text;
    return path(name);
  }
  std::string solve(const std::string& problem_file) {
    return "solve --problem '" + problem_file + "' -t 30";
  }
  std::string validate(const std::string& problem_file, const std::string& plan) {
    return "validate --problem '" + problem_file + "' --plan '" + plan + "'";
  }
};

const std::string kWall = (kRoot / "tests/data/wall.obj").string();
const std::string kNanWall = (kRoot / "tests/data/wall-nan-vertex.obj").string();

TEST_F(HostileGeometryCli, WorkspaceMeshWithANanVertexIsBadInput) {
  // The same problem with the intact wall solves, and gives the plan to validate.
  const std::string good = write("good.yaml", problem(kWall));
  ASSERT_EQ(run(solve(good) + " -o '" + path("plan.json") + "'"), 0) << err();

  // Before: the NaN vertex turned the mesh off in FCL, and the plan was "valid" through it.
  const std::string bad = write("bad.yaml", problem(kNanWall));
  EXPECT_EQ(run(solve(bad)), 2) << out();
  expectOneLineError(err(), {kNanWall + ":4: vertex 3 has a non-finite coordinate (nan)"});
  EXPECT_EQ(out(), "");
  EXPECT_EQ(run(validate(bad, path("plan.json"))), 2) << out();
  expectOneLineError(err(), {kNanWall + ":4: vertex 3 has a non-finite coordinate (nan)"});
}

TEST_F(HostileGeometryCli, WorkspaceMeshPlacedOrScaledFarOutIsBadInput) {
  for (const char* extra : {", pose: [1e300, 0, 0, 0]", ", scale: [1, 1e300, 1]"}) {
    SCOPED_TRACE(extra);
    const std::string bad = write("far.yaml", problem(kWall, extra));
    EXPECT_EQ(run(solve(bad)), 2) << out();
    expectOneLineError(err(), {kWall, "beyond the coordinate bound"});
  }
}

TEST_F(HostileGeometryCli, RobotMeshWithANanVertexIsBadInput) {
  std::ofstream(path("nan.obj")) << "v -0.2 -0.2 0\nv 0.2 -0.2 0\nv 0 nan 0\nf 1 2 3\n";
  const std::string urdf =
      write("robot.urdf",
            "<robot name=\"tri\">\n<link name=\"base\">\n<collision>\n"
            "<geometry><mesh filename=\"nan.obj\"/></geometry>\n</collision>\n</link>\n</robot>\n");
  const std::string bad = write("robot.yaml", problem(kWall, "", urdf));
  EXPECT_EQ(run(solve(bad)), 2) << out();
  expectOneLineError(err(), {urdf + ":3: link 'base'",
                             path("nan.obj") + ":3: vertex 3 has a non-finite coordinate (nan)"});
}

TEST_F(HostileGeometryCli, MalformedUrdfNumberIsOneLineWithoutUrdfdomsLog) {
  // urdfdom logs its complaint on stderr and drops the link's collision elements.
  const std::string urdf = write("robot.urdf",
                                 "<robot name=\"r\">\n<link name=\"base\">\n<collision>\n"
                                 "<geometry><cylinder radius=\"0.25\" length=\"abc\"/></geometry>\n"
                                 "</collision>\n</link>\n</robot>\n");
  const std::string bad = write("robot.yaml", problem(kWall, "", urdf));
  EXPECT_EQ(run(solve(bad)), 2) << out();
  expectOneLineError(err(), {urdf + ":4: link 'base'", "'abc' is not a number"});
}

}  // namespace
}  // namespace mrmp
