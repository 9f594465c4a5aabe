#include "geometry/mesh_loader.hpp"

#include <array>
#include <vector>

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "mrmp/error.hpp"

namespace mrmp {
namespace {

// Appends the triangles of `node`'s meshes, and of its children's, to `out`; `parent` is the
// transform from the node's parent frame to the scene root.
void appendNode(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
                TriangleMesh& out) {
  const aiMatrix4x4 to_root = parent * node.mTransformation;
  for (unsigned i = 0; i < node.mNumMeshes; ++i) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[i]];
    // Only vertices of triangles are kept: points and lines left by the triangulation are
    // dropped with their vertices, which would otherwise widen the mesh's bounds.
    std::vector<int> index(mesh.mNumVertices, -1);
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;
      std::array<int, 3> triangle{};
      for (int k = 0; k < 3; ++k) {
        int& slot = index[face.mIndices[k]];
        if (slot < 0) {
          const aiVector3D p = to_root * mesh.mVertices[face.mIndices[k]];
          slot = static_cast<int>(out.vertices.size());
          out.vertices.emplace_back(p.x, p.y, p.z);
        }
        triangle[k] = slot;
      }
      out.triangles.push_back(triangle);
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) {
    appendNode(scene, *node.mChildren[c], to_root, out);
  }
}

}  // namespace

std::shared_ptr<const TriangleMesh> loadMesh(const std::string& path) {
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  // Only positions matter: without normals, texture coordinates and colours, vertices that
  // differ only in those (an STL corner has one normal per facet) are joined too.
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS,
                              aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                  aiComponent_COLORS | aiComponent_TEXCOORDS);
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_RemoveComponent | aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (!scene) {
    const std::string message = importer.GetErrorString();
    throw ParseError(path, 0, message.empty() ? "cannot read the mesh" : message);
  }
  auto mesh = std::make_shared<TriangleMesh>();
  if (scene->mRootNode) appendNode(*scene, *scene->mRootNode, aiMatrix4x4(), *mesh);
  if (mesh->triangles.empty()) throw ParseError(path, 0, "no triangles");
  return mesh;
}

}  // namespace mrmp
