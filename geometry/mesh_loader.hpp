#pragma once
/// \file
/// Loading triangle meshes from files (OBJ, STL, Collada and the other formats assimp reads).

#include <memory>
#include <string>

#include "geometry/shape.hpp"

namespace mrmp {

/// Loads every mesh of the scene in `path` into one triangle mesh.
///
/// The file is read with assimp, triangulated (polygons are split into triangles, points and
/// lines are dropped, with their vertices) and vertices at identical positions are joined within
/// each of its meshes (normals, texture coordinates and colours are discarded first). All meshes
/// of the scene are merged, each transformed by the product of its node transforms from the
/// scene root, so the result is in the file's own frame.
///
/// Collada (.dae) files: their `<unit meter=...>` scale is applied, so a file in centimetres
/// comes out in metres, but their `<up_axis>` is ignored: the coordinates are used as written,
/// as URDF tools expect (assimp would otherwise rotate Z_UP files to its Y-up convention).
///
/// Throws ParseError(path, 0, ...) when the file is missing or unreadable (with assimp's
/// message) or holds no triangle ("no triangles").
std::shared_ptr<const TriangleMesh> loadMesh(const std::string& path);

}  // namespace mrmp
