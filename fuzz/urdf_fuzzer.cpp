// Fuzz target: URDF files (loadUrdf). The input is written next to a copy of
// tests/corpus/urdf/meshes, which the seeds name as `meshes/...`. A robot that loads must have
// collision geometry of finite, positive sizes at finite poses.

#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "mrmp/robots/urdf_robot.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mrmp;
  static const bool assets =
      (fuzz::copyAssets(MRMP_SOURCE_DIR "/tests/corpus/urdf/meshes", "meshes"), true);
  (void)assets;
  const std::string path = fuzz::writeInput("robot.urdf", data, size);
  RobotModel model;
  if (!fuzz::loads([&] { model = loadUrdf(path); }, path)) return 0;

  fuzz::check(!model.shapes.empty(), "collision geometry");
  for (const Shape& s : model.shapes) {
    fuzz::check(s.origin.matrix().allFinite(), "finite poses");
    fuzz::check(s.size.allFinite(), "finite sizes");
    if (s.kind == ShapeKind::Mesh) {
      fuzz::check(s.mesh && !s.mesh->vertices.empty() && !s.mesh->triangles.empty(), "a mesh");
      fuzz::check((s.size.array() != 0.0).all(), "non-zero mesh scales");
      for (const auto& v : s.mesh->vertices) fuzz::check(v.allFinite(), "finite mesh vertices");
      for (const auto& t : s.mesh->triangles) {
        for (const int i : t) {
          fuzz::check(i >= 0 && std::size_t(i) < s.mesh->vertices.size(), "mesh indices");
        }
      }
    } else {
      const int dims = s.kind == ShapeKind::Box ? 3 : s.kind == ShapeKind::Cylinder ? 2 : 1;
      for (int d = 0; d < dims; ++d) fuzz::check(s.size[d] > 0, "positive sizes");
    }
  }
  return 0;
}
