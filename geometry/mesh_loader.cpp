#include "mrmp/geometry/mesh_loader.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <vector>

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "mrmp/error.hpp"

namespace mrmp {
namespace {

std::string format(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

std::string format(const aiVector3D& v) {
  std::ostringstream out;
  out << "(" << v.x << ", " << v.y << ", " << v.z << ")";
  return out.str();
}

bool hasObjExtension(const std::string& path) {
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos) return false;
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == "obj";
}

// The whitespace-separated tokens of `line`.
std::vector<std::string_view> tokens(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    const std::size_t start = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

// Checks the vertex and face lines of an OBJ file as written, before assimp reads it: assimp
// stores coordinates as 32-bit floats (1e300 becomes inf), takes "abc" for a face index error,
// and its vertex joining merges a NaN vertex with its neighbours. Vertices and faces are numbered
// as in the file (from 1), with the line.
void checkObjText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return;  // assimp reports it
  struct FaceRef {
    int line;
    long long face;
    long long index;
  };
  std::vector<FaceRef> forward;  // positive indices beyond the vertices read so far
  long long vertices = 0;
  long long faces = 0;
  std::string text;
  for (int line = 1; std::getline(in, text); ++line) {
    const std::vector<std::string_view> t = tokens(text);
    if (t.empty()) continue;
    if (t[0] == "v") {
      ++vertices;
      const std::string label = "vertex " + std::to_string(vertices);
      if (t.size() < 4) throw ParseError(path, line, label + " has fewer than 3 coordinates");
      for (int k = 1; k <= 3; ++k) {
        std::string_view s = t[k];
        if (!s.empty() && s.front() == '+') s.remove_prefix(1);
        double x = 0;
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
        const bool whole = end == s.data() + s.size();
        bool overflow = false;
        if (ec == std::errc::result_out_of_range && whole) {
          // Overflow (1e400) or underflow (1e-400): strtod tells which.
          x = std::strtod(std::string(s).c_str(), nullptr);
          overflow = !std::isfinite(x);
        } else if (ec != std::errc() || !whole) {
          throw ParseError(path, line,
                           label + " coordinate '" + std::string(t[k]) + "' is not a number");
        }
        if (!std::isfinite(x) && !overflow) {
          throw ParseError(path, line,
                           label + " has a non-finite coordinate (" + std::string(t[k]) + ")");
        }
        if (overflow || std::abs(x) > kMaxCoordinate) {
          throw ParseError(path, line,
                           label + " coordinate " + std::string(t[k]) +
                               " lies beyond the coordinate bound " + format(kMaxCoordinate));
        }
      }
    } else if (t[0] == "f") {
      ++faces;
      const std::string label = "face " + std::to_string(faces);
      for (std::size_t k = 1; k < t.size(); ++k) {
        const std::string_view s = t[k].substr(0, t[k].find('/'));
        long long index = 0;
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), index);
        if (ec != std::errc() || end != s.data() + s.size()) {
          throw ParseError(path, line,
                           label + ": vertex index '" + std::string(t[k]) + "' is not an integer");
        }
        if (index == 0) {
          throw ParseError(path, line, label + ": vertex index 0 (OBJ indices start at 1)");
        }
        if (index < 0 && vertices + index < 0) {
          throw ParseError(path, line,
                           label + " refers to vertex " + std::to_string(index) + ", but only " +
                               std::to_string(vertices) + " vertices precede it");
        }
        if (index > vertices) forward.push_back({line, faces, index});
      }
    }
  }
  for (const FaceRef& ref : forward) {
    if (ref.index > vertices) {
      throw ParseError(path, ref.line,
                       "face " + std::to_string(ref.face) + " refers to vertex " +
                           std::to_string(ref.index) + ", but the file has " +
                           std::to_string(vertices) + " vertices");
    }
  }
}

// Checks the meshes as the importer produced them, before post-processing: every face index in
// range and every vertex a face uses finite. (Vertex joining would otherwise merge a NaN vertex
// with other vertices, hiding it.) Faces are numbered from 1 within their mesh.
void checkRawScene(const aiScene& scene, const std::string& path) {
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[m];
    std::string where;
    if (scene.mNumMeshes > 1) {
      where = "mesh " + std::to_string(m + 1) + " of " + std::to_string(scene.mNumMeshes);
      if (mesh.mName.length > 0) where += " ('" + std::string(mesh.mName.C_Str()) + "')";
      where += ", ";
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      const std::string label = where + "face " + std::to_string(f + 1);
      for (unsigned k = 0; k < face.mNumIndices; ++k) {
        const unsigned index = face.mIndices[k];
        if (index >= mesh.mNumVertices) {
          throw ParseError(path, 0,
                           label + " refers to vertex " + std::to_string(index + 1ull) +
                               ", but the mesh has " + std::to_string(mesh.mNumVertices) +
                               " vertices");
        }
        const aiVector3D& v = mesh.mVertices[index];
        if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) {
          const bool inf = std::isinf(v.x) || std::isinf(v.y) || std::isinf(v.z);
          throw ParseError(path, 0,
                           label + " has a vertex with a non-finite coordinate " + format(v) +
                               (inf ? " (values beyond 3.4e38 read as inf)" : ""));
        }
      }
    }
  }
}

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
  if (hasObjExtension(path)) checkObjText(path);
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  // Only positions matter: without normals, texture coordinates and colours, vertices that
  // differ only in those (an STL corner has one normal per facet) are joined too.
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS,
                              aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                  aiComponent_COLORS | aiComponent_TEXCOORDS);
  // Read without post-processing first, so the data is checked as the file gives it.
  const aiScene* scene = importer.ReadFile(path, 0);
  if (!scene) {
    const std::string message = importer.GetErrorString();
    throw ParseError(path, 0, message.empty() ? "cannot read the mesh" : message);
  }
  checkRawScene(*scene, path);
  scene = importer.ApplyPostProcessing(aiProcess_RemoveComponent | aiProcess_Triangulate |
                                       aiProcess_JoinIdenticalVertices);
  if (!scene) {
    const std::string message = importer.GetErrorString();
    throw ParseError(path, 0, message.empty() ? "cannot process the mesh" : message);
  }
  auto mesh = std::make_shared<TriangleMesh>();
  if (scene->mRootNode) appendNode(*scene, *scene->mRootNode, aiMatrix4x4(), *mesh);
  if (mesh->triangles.empty()) throw ParseError(path, 0, "no triangles");
  try {
    checkMesh(*mesh);  // node transforms may still move vertices out of bounds
  } catch (const std::invalid_argument& e) {
    throw ParseError(path, 0, e.what());
  }
  return mesh;
}

}  // namespace mrmp
