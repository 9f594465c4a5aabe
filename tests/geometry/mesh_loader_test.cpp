#include "geometry/mesh_loader.hpp"

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <gtest/gtest.h>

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

}  // namespace
