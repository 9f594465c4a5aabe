#include "mrmp/geometry/mesh_loader.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "mrmp/geometry/obstacle_set.hpp"
#include "mrmp/geometry/rigid_body.hpp"
#include "mrmp/error.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kSource(MRMP_SOURCE_DIR);

// A fresh folder under the temporary directory, removed with the fixture.
class MeshLoaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device rd;
    dir_ = fs::temp_directory_path() / ("mrmp_mesh_loader_" + std::to_string(rd()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) const {
    const fs::path path = dir_ / name;
    std::ofstream(path) << text;
    return path.string();
  }

  fs::path dir_;
};

Eigen::Vector3d minCorner(const mrmp::TriangleMesh& mesh) {
  Eigen::Vector3d lo = mesh.vertices.front();
  for (const auto& v : mesh.vertices) lo = lo.cwiseMin(v);
  return lo;
}

Eigen::Vector3d maxCorner(const mrmp::TriangleMesh& mesh) {
  Eigen::Vector3d hi = mesh.vertices.front();
  for (const auto& v : mesh.vertices) hi = hi.cwiseMax(v);
  return hi;
}

void expectValidIndices(const mrmp::TriangleMesh& mesh) {
  for (const auto& t : mesh.triangles) {
    for (int i : t) {
      EXPECT_GE(i, 0);
      EXPECT_LT(i, static_cast<int>(mesh.vertices.size()));
    }
  }
}

TEST_F(MeshLoaderTest, LoadsTheBundledStl) {
  const auto mesh = mrmp::loadMesh((kSource / "robots/models/meshes/wedge.stl").string());
  ASSERT_TRUE(mesh);
  EXPECT_EQ(mesh->triangles.size(), 8u);
  EXPECT_EQ(mesh->vertices.size(), 6u);  // identical STL corners are joined
  expectValidIndices(*mesh);
  EXPECT_TRUE(minCorner(*mesh).isApprox(Eigen::Vector3d(-0.3, -0.2, -0.1), 1e-6));
  EXPECT_TRUE(maxCorner(*mesh).isApprox(Eigen::Vector3d(0.3, 0.2, 0.1), 1e-6));
}

TEST_F(MeshLoaderTest, LoadsTheBundledObjMergingItsObjects) {
  const auto mesh = mrmp::loadMesh((kSource / "envs/data/warehouse.obj").string());
  EXPECT_EQ(mesh->triangles.size(), 60u);  // 5 boxes of 12 triangles
  EXPECT_EQ(mesh->vertices.size(), 40u);
  expectValidIndices(*mesh);
  EXPECT_NEAR(minCorner(*mesh).z(), -0.5, 1e-9);
  EXPECT_NEAR(maxCorner(*mesh).z(), 0.5, 1e-9);
}

TEST_F(MeshLoaderTest, TriangulatesPolygonsAndDropsLines) {
  const std::string path = write("quad.obj",
                                 "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 5 5 5\nv 6 6 6\n"
                                 "f 1 2 3 4\nl 5 6\n");
  const auto mesh = mrmp::loadMesh(path);
  EXPECT_EQ(mesh->triangles.size(), 2u);
  EXPECT_EQ(mesh->vertices.size(), 4u);  // the line's vertices are not kept
  expectValidIndices(*mesh);
}

TEST_F(MeshLoaderTest, AppliesColladaNodeTransformsAndUnitButNotUpAxis) {
  const std::string path = write("tri.dae", R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="centimeter" meter="0.01"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="tri">
      <mesh>
        <source id="tri-pos">
          <float_array id="tri-pos-array" count="9">0 0 0 100 0 0 0 100 0</float_array>
          <technique_common>
            <accessor source="#tri-pos-array" count="3" stride="3">
              <param name="X" type="float"/><param name="Y" type="float"/>
              <param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="tri-vtx"><input semantic="POSITION" source="#tri-pos"/></vertices>
        <triangles count="1">
          <input semantic="VERTEX" source="#tri-vtx" offset="0"/><p>0 1 2</p>
        </triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene">
      <node id="n">
        <matrix>1 0 0 200 0 1 0 300 0 0 1 400 0 0 0 1</matrix>
        <instance_geometry url="#tri"/>
      </node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)");
  const auto mesh = mrmp::loadMesh(path);
  ASSERT_EQ(mesh->triangles.size(), 1u);
  // Centimetres to metres, node translation applied, z stays up.
  EXPECT_TRUE(minCorner(*mesh).isApprox(Eigen::Vector3d(2, 3, 4), 1e-6));
  EXPECT_TRUE(maxCorner(*mesh).isApprox(Eigen::Vector3d(3, 4, 4), 1e-6));
}

TEST_F(MeshLoaderTest, MissingFileIsAParseError) {
  const std::string path = (dir_ / "missing.stl").string();
  try {
    mrmp::loadMesh(path);
    FAIL() << "expected a ParseError";
  } catch (const mrmp::ParseError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 0);
    EXPECT_NE(std::string(e.what()).find("missing.stl"), std::string::npos);
  }
}

TEST_F(MeshLoaderTest, UnreadableOrEmptyMeshesAreParseErrors) {
  EXPECT_THROW(mrmp::loadMesh(write("garbage.stl", "this is not a mesh\n")), mrmp::ParseError);
  EXPECT_THROW(mrmp::loadMesh(write("empty.obj", "")), mrmp::ParseError);
  try {
    mrmp::loadMesh(write("lines.obj", "v 0 0 0\nv 1 0 0\nl 1 2\n"));
    FAIL() << "expected a ParseError";
  } catch (const mrmp::ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("no triangles"), std::string::npos) << e.what();
  }
}

// The ParseError that loading `path` throws (fails the test when there is none).
mrmp::ParseError loadError(const std::string& path) {
  try {
    mrmp::loadMesh(path);
  } catch (const mrmp::ParseError& e) {
    return e;
  }
  ADD_FAILURE() << "expected a ParseError for " << path;
  return mrmp::ParseError(path, 0, "none");
}

// One line, naming the file and `part`.
void expectMessage(const mrmp::ParseError& e, const std::string& path, const std::string& part) {
  const std::string message = e.what();
  EXPECT_EQ(e.file(), path);
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find(part), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

constexpr char kTriangle[] = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

TEST_F(MeshLoaderTest, NonFiniteObjVertexNamesTheVertexAndLine) {
  // assimp reads "nan" as NaN and then joins the NaN vertex with its neighbours; the mesh would
  // reach FCL with NaN bounds and collide with nothing.
  for (const char* value : {"nan", "-nan", "NaN", "inf", "-inf"}) {
    SCOPED_TRACE(value);
    const std::string path =
        write("bad.obj", "v 0 0 0\nv 1 0 0\nv " + std::string(value) + " 1 0\nf 1 2 3\n");
    const mrmp::ParseError e = loadError(path);
    EXPECT_EQ(e.line(), 3);
    expectMessage(e, path, "vertex 3 has a non-finite coordinate (" + std::string(value) + ")");
  }
}

TEST_F(MeshLoaderTest, HugeObjCoordinatesAreRejectedAsWritten) {
  // 1e300 becomes inf in assimp's 32-bit floats; 1e400 overflows a double.
  for (const char* value : {"1e300", "-1e300", "1e400", "2e6"}) {
    SCOPED_TRACE(value);
    const std::string path =
        write("far.obj", "v 0 0 0\nv " + std::string(value) + " 0 0\nv 0 1 0\nf 1 2 3\n");
    const mrmp::ParseError e = loadError(path);
    EXPECT_EQ(e.line(), 2);
    expectMessage(e, path, "vertex 2 coordinate " + std::string(value) + " lies beyond");
  }
  // Within the bound, and tiny values, are fine.
  EXPECT_EQ(mrmp::loadMesh(write("ok.obj", "v 0 0 0\nv 1e5 1e-400 0\nv 0 1 0\nf 1 2 3\n"))
                ->triangles.size(),
            1u);
}

TEST_F(MeshLoaderTest, MalformedObjNumbersAreRejected) {
  const std::string path = write("abc.obj", "v 0 0 0\nv abc 0 0\nv 0 1 0\nf 1 2 3\n");
  const mrmp::ParseError e = loadError(path);
  EXPECT_EQ(e.line(), 2);
  expectMessage(e, path, "vertex 2 coordinate 'abc' is not a number");
  const std::string short_line = write("short.obj", "v 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  expectMessage(loadError(short_line), short_line, "vertex 1 has fewer than 3 coordinates");
}

TEST_F(MeshLoaderTest, ObjFaceIndexOutOfRangeNamesTheFace) {
  const std::string path = write("index.obj", std::string(kTriangle) + "f 1 2 3\nf 1 2 99\n");
  const mrmp::ParseError e = loadError(path);
  EXPECT_EQ(e.line(), 5);
  expectMessage(e, path, "face 2 refers to vertex 99, but the file has 3 vertices");
  const std::string zero = write("zero.obj", std::string(kTriangle) + "f 0 1 2\n");
  expectMessage(loadError(zero), zero, "face 1: vertex index 0");
  const std::string negative = write("negative.obj", std::string(kTriangle) + "f -1 -2 -4\n");
  expectMessage(loadError(negative), negative, "face 1 refers to vertex -4");
  // Relative indices and v/vt/vn forms are accepted.
  EXPECT_EQ(mrmp::loadMesh(write("rel.obj", std::string(kTriangle) + "vt 0 0\nf -3/1 -2/1 -1/1\n"))
                ->triangles.size(),
            1u);
}

TEST_F(MeshLoaderTest, NonFiniteStlVertexNamesTheFacet) {
  const std::string facet_ok =
      "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\n"
      "endfacet\n";
  for (const char* value : {"nan", "1e300"}) {
    SCOPED_TRACE(value);
    const std::string path =
        write("bad.stl", "solid t\n" + facet_ok + "facet normal 0 0 1\nouter loop\nvertex 0 0 0\n" +
                             "vertex " + value + " 0 0\nvertex 0 1 0\nendloop\nendfacet\n" +
                             "endsolid t\n");
    expectMessage(loadError(path), path, "face 2 has a vertex with a non-finite coordinate");
  }
}

TEST_F(MeshLoaderTest, AllDegenerateMeshIsRejected) {
  // Collinear corners, and a repeated corner: the mesh bounds no area.
  const std::string path =
      write("line.obj", "v 0 0 0\nv 1 1 1\nv 2 2 2\nv 0 1 0\nf 1 2 3\nf 1 1 4\n");
  expectMessage(loadError(path), path, "every triangle of the mesh is degenerate");
  // One degenerate triangle among proper ones is kept.
  const auto mesh =
      mrmp::loadMesh(write("sliver.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nf 1 2 3\nf 1 2 4\n"));
  EXPECT_EQ(mesh->triangles.size(), 2u);
}

TEST_F(MeshLoaderTest, EmptyMeshesNameTheFile) {
  for (const char* text : {"", "# nothing\n", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"}) {
    SCOPED_TRACE(text);
    const std::string path = write("empty.obj", text);
    try {
      mrmp::loadMesh(path);
      FAIL() << "expected a ParseError";
    } catch (const mrmp::ParseError& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
  }
}

TEST(CheckMeshTest, RejectsWhatFclCannotUse) {
  auto expectInvalid = [](const mrmp::TriangleMesh& mesh, const std::string& part) {
    try {
      mrmp::checkMesh(mesh);
      ADD_FAILURE() << "expected std::invalid_argument naming " << part;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  mrmp::TriangleMesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.triangles = {{0, 1, 2}};
  EXPECT_NO_THROW(mrmp::checkMesh(mesh));
  expectInvalid(mrmp::TriangleMesh{}, "no triangles");
  mrmp::TriangleMesh bad = mesh;
  bad.triangles.push_back({0, 1, 3});
  expectInvalid(bad, "triangle 2 refers to vertex 4, but the mesh has 3 vertices");
  bad = mesh;
  bad.triangles.push_back({-1, 1, 2});
  expectInvalid(bad, "triangle 2 refers to vertex 0");
  bad = mesh;
  bad.vertices[1].y() = std::nan("");
  expectInvalid(bad, "vertex 2 has a non-finite coordinate");
  bad = mesh;
  bad.vertices[2].z() = 1e300;
  expectInvalid(bad, "vertex 3 at (0, 1, 1e+300) lies beyond the coordinate bound");
  // Every shape made from a bad mesh, or placed or scaled out of bounds, is rejected.
  bad = mesh;
  bad.vertices[0].x() = std::numeric_limits<double>::infinity();
  EXPECT_THROW(mrmp::Shape::meshShape(std::make_shared<mrmp::TriangleMesh>(bad)),
               std::invalid_argument);
  const auto good = std::make_shared<const mrmp::TriangleMesh>(mesh);
  EXPECT_THROW(mrmp::Shape::meshShape(good, Eigen::Vector3d(1, std::nan(""), 1)),
               std::invalid_argument);
  EXPECT_THROW(mrmp::Shape::meshShape(good, Eigen::Vector3d(1, 1e300, 1)), std::invalid_argument);
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translate(Eigen::Vector3d(1e300, 0, 0));
  EXPECT_THROW(mrmp::Shape::meshShape(good, Eigen::Vector3d::Ones(), far), std::invalid_argument);
  EXPECT_THROW(mrmp::checkShape(mrmp::Shape::meshShape(good), far), std::invalid_argument);
}

TEST(CheckShapeTest, PrimitivesNeedFinitePositiveSizesAndFinitePoses) {
  const double nan = std::nan("");
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(mrmp::Shape::box(1, nan, 1), std::invalid_argument);
  EXPECT_THROW(mrmp::Shape::box(1, inf, 1), std::invalid_argument);
  EXPECT_THROW(mrmp::Shape::box(1, -1, 1), std::invalid_argument);
  EXPECT_THROW(mrmp::Shape::box(1, 1e300, 1), std::invalid_argument);
  EXPECT_THROW(mrmp::Shape::sphere(inf), std::invalid_argument);
  EXPECT_THROW(mrmp::Shape::cylinder(1, nan), std::invalid_argument);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation().x() = nan;
  EXPECT_THROW(mrmp::Shape::sphere(1, pose), std::invalid_argument);
  EXPECT_THROW(mrmp::checkShape(mrmp::Shape::sphere(1), pose), std::invalid_argument);
  // A shape built by hand is checked when FCL geometry is made from it.
  mrmp::Shape by_hand;
  by_hand.size = {1, nan, 1};
  EXPECT_THROW(mrmp::RigidBody({by_hand}), std::invalid_argument);
  mrmp::ObstacleSet set;
  EXPECT_THROW(set.add(by_hand), std::invalid_argument);
  EXPECT_THROW(set.add(mrmp::Shape::box(1, 1, 1), pose), std::invalid_argument);
  EXPECT_EQ(set.size(), 0u);
}

}  // namespace
