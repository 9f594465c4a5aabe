#include "mrmp/robots/urdf_robot.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <console_bridge/console.h>
#include <gtest/gtest.h>

#include "mrmp/geometry/rigid_body.hpp"
#include "mrmp/error.hpp"

namespace fs = std::filesystem;

namespace {

using mrmp::ShapeKind;

const fs::path kModels = fs::path(MRMP_SOURCE_DIR) / "robots" / "models";

mrmp::RobotModel bundled(const std::string& name) {
  return mrmp::loadUrdf((kModels / name).string());
}

// The message of the ParseError that `f` throws (fails the test when it throws none).
template <typename F>
std::string parseErrorOf(F&& f, const std::string& file) {
  try {
    f();
  } catch (const mrmp::ParseError& e) {
    EXPECT_EQ(e.file(), file);
    return e.what();
  }
  ADD_FAILURE() << "expected a ParseError";
  return {};
}

std::string oneLink(const std::string& link_body) {
  return "<robot name=\"r\"><link name=\"base\">" + link_body + "</link></robot>";
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST(BundledRobotsTest, Disc) {
  const auto model = bundled("disc.urdf");
  EXPECT_EQ(model.name, "disc");
  ASSERT_EQ(model.shapes.size(), 1u);
  EXPECT_EQ(model.shapes[0].kind, ShapeKind::Cylinder);
  EXPECT_DOUBLE_EQ(model.shapes[0].size.x(), 0.25);
  EXPECT_DOUBLE_EQ(model.shapes[0].size.y(), 0.2);
  EXPECT_TRUE(model.shapes[0].origin.isApprox(Eigen::Isometry3d::Identity()));
}

TEST(BundledRobotsTest, Square) {
  const auto model = bundled("square.urdf");
  EXPECT_EQ(model.name, "square");
  ASSERT_EQ(model.shapes.size(), 1u);
  EXPECT_EQ(model.shapes[0].kind, ShapeKind::Box);
  EXPECT_TRUE(model.shapes[0].size.isApprox(Eigen::Vector3d(0.5, 0.5, 1)));
  EXPECT_TRUE(model.shapes[0].origin.isApprox(Eigen::Isometry3d::Identity()));
}

TEST(BundledRobotsTest, CarComposesTheCabinJoint) {
  const auto model = bundled("car.urdf");
  EXPECT_EQ(model.name, "car");
  ASSERT_EQ(model.shapes.size(), 2u);
  EXPECT_EQ(model.shapes[0].kind, ShapeKind::Box);
  EXPECT_TRUE(model.shapes[0].size.isApprox(Eigen::Vector3d(0.8, 0.4, 0.3)));
  EXPECT_TRUE(model.shapes[0].origin.isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_EQ(model.shapes[1].kind, ShapeKind::Box);
  EXPECT_TRUE(model.shapes[1].size.isApprox(Eigen::Vector3d(0.3, 0.3, 0.2)));
  EXPECT_TRUE(model.shapes[1].origin.translation().isApprox(Eigen::Vector3d(-0.1, 0, 0.25)));
  EXPECT_TRUE(model.shapes[1].origin.linear().isApprox(Eigen::Matrix3d::Identity()));
}

TEST(BundledRobotsTest, MeshRobot) {
  const auto model = bundled("mesh_robot.urdf");
  EXPECT_EQ(model.name, "mesh_robot");
  ASSERT_EQ(model.shapes.size(), 1u);
  EXPECT_EQ(model.shapes[0].kind, ShapeKind::Mesh);
  ASSERT_TRUE(model.shapes[0].mesh);
  EXPECT_EQ(model.shapes[0].mesh->triangles.size(), 8u);
  EXPECT_TRUE(model.shapes[0].size.isApprox(Eigen::Vector3d::Ones()));
}

TEST(BundledRobotsTest, AllMakeRigidBodies) {
  for (const char* name : {"disc.urdf", "square.urdf", "car.urdf", "mesh_robot.urdf"}) {
    const mrmp::RigidBody body(bundled(name).shapes);
    EXPECT_GT(body.planarRadius(), 0.2) << name;
  }
}

// A fresh folder under the temporary directory, removed with the fixture.
class UrdfFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device rd;
    dir_ = fs::temp_directory_path() / ("mrmp_urdf_" + std::to_string(rd()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const fs::path& relative, const std::string& text) const {
    const fs::path path = dir_ / relative;
    fs::create_directories(path.parent_path());
    std::ofstream(path) << text;
    return path.string();
  }
  std::string copyWedge(const fs::path& relative) const {
    const fs::path path = dir_ / relative;
    fs::create_directories(path.parent_path());
    fs::copy_file(kModels / "meshes" / "wedge.stl", path);
    return path.string();
  }

  fs::path dir_;
};

TEST_F(UrdfFilesTest, ComposesRotatedJointsAndKeepsEveryCollision) {
  const std::string path = write("chain.urdf", R"(<robot name="chain">
  <link name="base">
    <collision><geometry><box size="1 1 1"/></geometry></collision>
    <collision><origin xyz="0 0 1"/><geometry><sphere radius="0.3"/></geometry></collision>
  </link>
  <link name="arm">
    <visual><geometry><capsule radius="1" length="2"/></geometry></visual>
  </link>
  <link name="tip">
    <collision><origin xyz="0.5 0 0"/><geometry><cylinder radius="0.1" length="0.4"/></geometry>
    </collision>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="arm"/>
    <origin xyz="1 0 0" rpy="0 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="j2" type="prismatic">
    <parent link="arm"/><child link="tip"/>
    <origin xyz="1 0 0"/>
    <axis xyz="1 0 0"/><limit lower="0" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>)");
  const auto model = mrmp::loadUrdf(path);
  EXPECT_EQ(model.name, "chain");
  ASSERT_EQ(model.shapes.size(), 3u);
  EXPECT_EQ(model.shapes[0].kind, ShapeKind::Box);
  EXPECT_EQ(model.shapes[1].kind, ShapeKind::Sphere);
  EXPECT_TRUE(model.shapes[1].origin.translation().isApprox(Eigen::Vector3d(0, 0, 1)));
  // tip = T(1, 0, 0) Rz(90) T(1, 0, 0), then its collision origin T(0.5, 0, 0).
  const auto& tip = model.shapes[2];
  EXPECT_EQ(tip.kind, ShapeKind::Cylinder);
  EXPECT_TRUE(tip.origin.translation().isApprox(Eigen::Vector3d(1, 1.5, 0), 1e-9))
      << tip.origin.translation().transpose();
  EXPECT_TRUE(tip.origin.linear().isApprox(
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix(), 1e-9));
}

TEST_F(UrdfFilesTest, MeshPathsScaleAndSharing) {
  const std::string mesh = copyWedge("meshes/w.stl");
  const std::string path =
      write("robot.urdf", oneLink("<collision><geometry><mesh filename=\"meshes/w.stl\" "
                                  "scale=\"2 2 1\"/></geometry></collision>"
                                  "<collision><geometry><mesh filename=\"" +
                                  mesh +
                                  "\"/></geometry></collision>"
                                  "<collision><geometry><mesh filename=\"file://" +
                                  mesh + "\"/></geometry></collision>"));
  const auto model = mrmp::loadUrdf(path);
  ASSERT_EQ(model.shapes.size(), 3u);
  EXPECT_TRUE(model.shapes[0].size.isApprox(Eigen::Vector3d(2, 2, 1)));
  EXPECT_TRUE(model.shapes[1].size.isApprox(Eigen::Vector3d::Ones()));
  // The same file is loaded once.
  EXPECT_EQ(model.shapes[0].mesh, model.shapes[1].mesh);
  EXPECT_EQ(model.shapes[1].mesh, model.shapes[2].mesh);
}

TEST_F(UrdfFilesTest, PackageUrisResolveThroughPackagePaths) {
  copyWedge("share/my_pkg/meshes/w.stl");
  const std::string path =
      write("elsewhere/robot.urdf",
            oneLink("<collision><geometry><mesh filename=\"package://my_pkg/meshes/w.stl\"/>"
                    "</geometry></collision>"));
  const std::string message = parseErrorOf([&] { mrmp::loadUrdf(path); }, path);
  EXPECT_TRUE(contains(message, "package 'my_pkg'")) << message;
  EXPECT_TRUE(contains(message, "link 'base'")) << message;

  mrmp::UrdfOptions options;
  options.package_paths = {(dir_ / "nothing_here").string(), (dir_ / "share").string()};
  const auto model = mrmp::loadUrdf(path, options);
  ASSERT_EQ(model.shapes.size(), 1u);
  EXPECT_EQ(model.shapes[0].mesh->triangles.size(), 8u);
}

TEST_F(UrdfFilesTest, PackageUrisResolveThroughTheUrdfFolderAndItsParents) {
  copyWedge("ws/my_pkg/meshes/w.stl");
  const std::string xml = oneLink(
      "<collision><geometry><mesh filename=\"package://my_pkg/meshes/w.stl\"/></geometry>"
      "</collision>");
  // The URDF inside the package: an enclosing folder is the package.
  EXPECT_EQ(mrmp::loadUrdf(write("ws/my_pkg/urdf/robot.urdf", xml)).shapes.size(), 1u);
  // The URDF next to the package: the package is a folder of one of its parents.
  EXPECT_EQ(mrmp::loadUrdf(write("ws/other/robot.urdf", xml)).shapes.size(), 1u);
  // parseUrdf starts from base_dir.
  EXPECT_EQ(mrmp::parseUrdf(xml, "text", (dir_ / "ws").string()).shapes.size(), 1u);
}

TEST_F(UrdfFilesTest, MissingMeshNamesTheLinkAndThePath) {
  const std::string path =
      write("robot.urdf",
            "<robot name=\"r\">\n<link name=\"wheel\">\n<collision>\n<geometry>\n"
            "<mesh filename=\"meshes/none.stl\"/>\n</geometry>\n</collision>\n</link>\n</robot>\n");
  try {
    mrmp::loadUrdf(path);
    FAIL() << "expected a ParseError";
  } catch (const mrmp::ParseError& e) {
    const std::string message = e.what();
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 3);  // the <collision> element
    EXPECT_TRUE(contains(message, "link 'wheel'")) << message;
    EXPECT_TRUE(contains(message, (dir_ / "meshes" / "none.stl").string())) << message;
  }
}

TEST_F(UrdfFilesTest, UnreadableMeshIsAParseError) {
  write("meshes/bad.stl", "not a mesh\n");
  const std::string path = write(
      "robot.urdf",
      oneLink("<collision><geometry><mesh filename=\"meshes/bad.stl\"/></geometry></collision>"));
  const std::string message = parseErrorOf([&] { mrmp::loadUrdf(path); }, path);
  EXPECT_TRUE(contains(message, "link 'base'")) << message;
  EXPECT_TRUE(contains(message, "bad.stl")) << message;
}

TEST(UrdfErrorsTest, MissingFile) {
  const std::string path = (kModels / "no_such_robot.urdf").string();
  parseErrorOf([&] { mrmp::loadUrdf(path); }, path);
}

TEST(UrdfErrorsTest, MalformedXml) {
  const std::string message = parseErrorOf(
      [] { mrmp::parseUrdf("<robot name=\"r\">\n<link name=\"a\">\n", "broken.urdf", ""); },
      "broken.urdf");
  EXPECT_TRUE(contains(message, "malformed URDF")) << message;
  EXPECT_TRUE(contains(parseErrorOf([] { mrmp::parseUrdf("", "empty.urdf", ""); }, "empty.urdf"),
                       "malformed URDF"));
  EXPECT_TRUE(contains(parseErrorOf([] { mrmp::parseUrdf("<robt/>", "x.urdf", ""); }, "x.urdf"),
                       "no <robot> element"));
}

TEST(UrdfErrorsTest, DescriptionRejectedByUrdfdom) {
  // Well-formed XML, but the joint names a link that does not exist (urdfdom logs why).
  const std::string xml = R"(<robot name="r">
  <link name="a"><collision><geometry><box size="1 1 1"/></geometry></collision></link>
  <joint name="j" type="fixed"><parent link="a"/><child link="missing"/></joint>
</robot>)";
  const std::string message =
      parseErrorOf([&] { mrmp::parseUrdf(xml, "bad.urdf", ""); }, "bad.urdf");
  EXPECT_TRUE(contains(message, "malformed URDF")) << message;
}

TEST(UrdfErrorsTest, UnsupportedGeometry) {
  const std::string xml =
      "<robot name=\"r\">\n<link name=\"body\">\n<collision>\n<geometry>\n"
      "<capsule radius=\"1\" length=\"2\"/>\n</geometry>\n</collision>\n"
      "</link>\n</robot>\n";
  try {
    mrmp::parseUrdf(xml, "caps.urdf", "");
    FAIL() << "expected a ParseError";
  } catch (const mrmp::ParseError& e) {
    const std::string message = e.what();
    EXPECT_EQ(e.line(), 5);
    EXPECT_TRUE(contains(message, "link 'body'")) << message;
    EXPECT_TRUE(contains(message, "unsupported")) << message;
    EXPECT_TRUE(contains(message, "capsule")) << message;
  }
  const std::string empty = parseErrorOf(
      [] { mrmp::parseUrdf(oneLink("<collision><geometry/></collision>"), "e.urdf", ""); },
      "e.urdf");
  EXPECT_TRUE(contains(empty, "link 'base'")) << empty;
}

TEST(UrdfErrorsTest, InvalidSizes) {
  const std::string message = parseErrorOf(
      [] {
        mrmp::parseUrdf(oneLink("<collision><geometry><box size=\"1 0 1\"/></geometry>"
                                "</collision>"),
                        "flat.urdf", "");
      },
      "flat.urdf");
  EXPECT_TRUE(contains(message, "link 'base'")) << message;
}

TEST(UrdfErrorsTest, NoCollisionGeometry) {
  const std::string xml = oneLink("<visual><geometry><box size=\"1 1 1\"/></geometry></visual>");
  const std::string message =
      parseErrorOf([&] { mrmp::parseUrdf(xml, "ghost.urdf", ""); }, "ghost.urdf");
  EXPECT_TRUE(contains(message, "no collision geometry")) << message;
}

// A robot of two links; `arm_collision` is the arm's collision element, on line 6.
std::string twoLinks(const std::string& arm_collision, const std::string& joint_origin = "") {
  return "<robot name=\"r\">\n"
         "<link name=\"base\">\n"
         "<collision><geometry><box size=\"1 1 1\"/></geometry></collision>\n"
         "</link>\n"
         "<link name=\"arm\">\n" +
         arm_collision +
         "\n"
         "</link>\n"
         "<joint name=\"j\" type=\"fixed\"><parent link=\"base\"/><child link=\"arm\"/>" +
         joint_origin + "</joint>\n</robot>\n";
}

// Parses `xml` as "bad.urdf", expecting a ParseError on `line` that names the arm, and nothing
// printed on stderr (urdfdom's console messages are captured).
std::string expectArmError(const std::string& xml, int line) {
  ::testing::internal::CaptureStderr();
  std::string message;
  try {
    mrmp::parseUrdf(xml, "bad.urdf", "");
    ADD_FAILURE() << "expected a ParseError for\n" << xml;
  } catch (const mrmp::ParseError& e) {
    message = e.what();
    EXPECT_EQ(e.file(), "bad.urdf");
    EXPECT_EQ(e.line(), line) << message;
  }
  const std::string printed = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(printed, "");
  EXPECT_TRUE(contains(message, "bad.urdf:" + std::to_string(line) + ": ")) << message;
  EXPECT_TRUE(contains(message, "link 'arm'")) << message;
  EXPECT_FALSE(contains(message, "\n")) << message;
  return message;
}

TEST(UrdfErrorsTest, MalformedNumbersNameTheFileLinkAndLine) {
  // urdfdom drops every collision element of a link with a malformed number and returns the
  // rest of the robot: it used to be planned without its arm.
  struct Case {
    std::string collision;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {R"(<collision><geometry><box size="abc"/></geometry></collision>)",
       "<box> size=\"abc\": 'abc' is not a number"},
      {R"(<collision><geometry><box size="1 -1 1"/></geometry></collision>)",
       "<box> size=\"1 -1 1\": must be positive"},
      {R"(<collision><geometry><box size="1 1"/></geometry></collision>)",
       "expected 3 numbers, got 2"},
      {R"(<collision><geometry><box/></geometry></collision>)", "<box> size is missing"},
      {R"(<collision><geometry><sphere radius="nan"/></geometry></collision>)",
       "<sphere> radius=\"nan\": 'nan' is not finite"},
      {R"(<collision><geometry><sphere radius="1abc"/></geometry></collision>)",
       "'1abc' is not a number"},
      {R"(<collision><geometry><cylinder radius="0.1" length="inf"/></geometry></collision>)",
       "<cylinder> length=\"inf\": 'inf' is not finite"},
      {R"(<collision><geometry><cylinder radius="0.1"/></geometry></collision>)",
       "<cylinder> length is missing"},
      {R"(<collision><origin xyz="1 2"/><geometry><box size="1 1 1"/></geometry></collision>)",
       "<origin> xyz=\"1 2\": expected 3 numbers, got 2"},
      {R"(<collision><origin rpy="a b c"/><geometry><box size="1 1 1"/></geometry></collision>)",
       "<origin> rpy=\"a b c\": 'a' is not a number"},
      {R"(<collision><geometry><mesh filename="w.stl" scale="nan 1 1"/></geometry></collision>)",
       "<mesh> scale=\"nan 1 1\": 'nan' is not finite"},
      {R"(<collision><geometry><mesh filename="w.stl" scale="0 1 1"/></geometry></collision>)",
       "<mesh> scale=\"0 1 1\": must be non-zero"},
      {R"(<collision><geometry><mesh/></geometry></collision>)", "<mesh> filename is missing"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.collision);
    const std::string message = expectArmError(twoLinks(c.collision), 6);
    EXPECT_TRUE(contains(message, c.expected)) << message;
  }
  // A bad element next to a good one in the same link: urdfdom would drop both.
  const std::string message =
      expectArmError(twoLinks("<collision><geometry><sphere radius=\"0.2\"/></geometry></collision>"
                              "<collision><geometry><box size=\"abc\"/></geometry></collision>"),
                     6);
  EXPECT_TRUE(contains(message, "'abc' is not a number")) << message;
}

TEST(UrdfErrorsTest, GeometryPlacedOutOfBoundsNamesTheLink) {
  // A joint far out puts the arm's box beyond the coordinate bound.
  const std::string message =
      expectArmError(twoLinks("<collision><geometry><box size=\"1 1 1\"/></geometry></collision>",
                              "<origin xyz=\"1e300 0 0\"/>"),
                     6);
  EXPECT_TRUE(contains(message, "beyond the coordinate bound")) << message;
}

TEST(UrdfErrorsTest, ElementsUrdfdomRejectsFailWithItsReasonsOnOneLine) {
  // urdfdom rejects the joint; its log is folded into the message instead of printed.
  const std::string xml = R"(<robot name="r">
  <link name="a"><collision><geometry><box size="1 1 1"/></geometry></collision></link>
  <link name="b"><collision><geometry><box size="1 1 1"/></geometry></collision></link>
  <joint name="j" type="fixed"><parent link="a"/><child link="b"/><origin xyz="nan 0 0"/></joint>
</robot>)";
  ::testing::internal::CaptureStderr();
  const std::string message =
      parseErrorOf([&] { mrmp::parseUrdf(xml, "joint.urdf", ""); }, "joint.urdf");
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  EXPECT_TRUE(contains(message, "malformed URDF: rejected by urdfdom: ")) << message;
  EXPECT_TRUE(contains(message, "nan")) << message;
  EXPECT_FALSE(contains(message, "\n")) << message;
}

// Records what console_bridge passes to it.
class RecordingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel, const char*, int) override {
    messages.push_back(text);
  }
  std::vector<std::string> messages;
};

TEST(UrdfErrorsTest, ConsoleBridgeHandlerIsRestoredAfterAParse) {
  RecordingHandler recorder;
  console_bridge::useOutputHandler(&recorder);
  EXPECT_THROW(mrmp::parseUrdf(twoLinks("<collision><geometry><box size=\"abc\"/></geometry>"
                                        "</collision>"),
                               "bad.urdf", ""),
               mrmp::ParseError);
  const std::string xml = R"(<robot name="r">
  <link name="a"><collision><geometry><box size="1 1 1"/></geometry></collision></link>
  <joint name="j" type="fixed"><parent link="a"/><child link="missing"/></joint>
</robot>)";
  EXPECT_THROW(mrmp::parseUrdf(xml, "bad.urdf", ""), mrmp::ParseError);
  EXPECT_TRUE(recorder.messages.empty());
  EXPECT_EQ(console_bridge::getOutputHandler(), &recorder);
  CONSOLE_BRIDGE_logError("after the parse");
  ASSERT_EQ(recorder.messages.size(), 1u);
  EXPECT_TRUE(contains(recorder.messages[0], "after the parse"));
  console_bridge::restorePreviousOutputHandler();
}

TEST_F(UrdfFilesTest, MeshWithANonFiniteVertexNamesTheUrdfLinkAndMesh) {
  write("meshes/nan.obj", "v 0 0 0\nv nan 1 0\nv 0 1 0\nf 1 2 3\n");
  const std::string path =
      write("robot.urdf", twoLinks("<collision><geometry><mesh filename=\""
                                   "meshes/nan.obj\"/></geometry></collision>"));
  try {
    mrmp::loadUrdf(path);
    FAIL() << "expected a ParseError";
  } catch (const mrmp::ParseError& e) {
    const std::string message = e.what();
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 6);
    EXPECT_TRUE(contains(message, "link 'arm'")) << message;
    EXPECT_TRUE(contains(message, "nan.obj:2: vertex 2 has a non-finite coordinate (nan)"))
        << message;
  }
}

}  // namespace
