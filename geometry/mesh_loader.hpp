#pragma once
/// \file
/// Loading triangle meshes from files (OBJ, STL, Collada and the other formats assimp reads).

#include <memory>
#include <string>

#include "mrmp/geometry/shape.hpp"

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
/// The data is checked before assimp's post-processing can hide a problem (its vertex joining
/// merges a NaN vertex with others): every face index must be in range and every vertex a face
/// uses finite; afterwards the merged mesh must pass checkMesh (vertices within kMaxCoordinate
/// after the node transforms, at least one triangle of non-zero area; isolated degenerate
/// triangles are kept, see TriangleMesh). OBJ files are also checked as written, since assimp
/// reads coordinates as 32-bit floats (1e300 becomes inf): each `v` line needs three finite
/// numbers within kMaxCoordinate and each `f` index must name an existing vertex; these errors
/// carry the line and number vertices and faces as the file does.
///
/// Throws ParseError(path, line, ...) naming the vertex or face (e.g. "box.obj:3: vertex 3 has a
/// non-finite coordinate (nan)"), or ParseError(path, 0, ...) when the file is missing or
/// unreadable (with assimp's message) or holds no triangle ("no triangles"). Never returns a
/// mesh that FCL cannot use.
std::shared_ptr<const TriangleMesh> loadMesh(const std::string& path);

}  // namespace mrmp
