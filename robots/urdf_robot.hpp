#pragma once
/// \file
/// Robot collision geometry from URDF descriptions.

#include <string>
#include <vector>

#include "mrmp/geometry/shape.hpp"

namespace mrmp {

/// How loadUrdf and parseUrdf find mesh files.
struct UrdfOptions {
  /// Folders that hold packages: `package://NAME/rest` resolves to `P/NAME/rest` for the first
  /// path P here with a folder NAME. Failing that, the URDF's folder and each of its parents D
  /// are tried in turn, nearest first: D itself when it is named NAME, else `D/NAME`.
  std::vector<std::string> package_paths;
};

/// The collision geometry of a robot description.
struct RobotModel {
  /// The robot's name (the name attribute of `<robot>`).
  std::string name;
  /// Every `<collision>` element of every link, in the root (base) link's frame with every
  /// joint at position zero. Links come depth-first from the root, each link's elements in
  /// file order.
  std::vector<Shape> shapes;
};

/// Loads the URDF file at `path`; meshes given by relative paths are resolved against its
/// folder. See parseUrdf.
RobotModel loadUrdf(const std::string& path, const UrdfOptions& options = {});

/// Parses URDF text. `source_name` names it in errors; `base_dir` is the folder relative mesh
/// paths are resolved against (the current folder when empty) and where package lookups start.
///
/// Geometry: box (size), cylinder (radius, length, along z), sphere (radius) and mesh
/// (filename: `package://NAME/...`, `file://...`, an absolute path or a path relative to
/// `base_dir`; scale). Each link's pose composes the joint origins from the root, every joint
/// (fixed, revolute, continuous, prismatic...) at zero; each shape's origin is its link's pose
/// composed with the `<collision>` origin. `<visual>` elements are ignored and not checked.
///
/// Every `<collision>` element is checked before urdfdom reads it, since urdfdom drops all of a
/// link's collision elements when one is malformed and only logs why: `<origin>` xyz and rpy
/// (three finite numbers each, when given), box size (three positive numbers), sphere radius,
/// cylinder radius and length (positive), mesh filename (present) and scale (three finite
/// non-zero numbers, when given). Numbers are parsed strictly: the whole value, finite. After
/// urdfdom has parsed, each link must still have every `<collision>` element the text declares,
/// and every shape, placed in the root frame, must pass checkShape (coordinates within
/// kMaxCoordinate).
///
/// Throws ParseError naming `source_name` (with the line when known) for malformed XML or a
/// description urdfdom rejects ("malformed URDF"), a malformed or missing number, unsupported
/// geometry, a package or mesh file that cannot be found or read or that loadMesh rejects
/// (naming the link and the resolved path), invalid sizes and a robot without any collision
/// geometry; errors about a collision element name the link and the element's line. What
/// urdfdom logs through console_bridge during the parse is captured (not printed) and, when
/// the parse fails, folded into the message; its errors fail the parse even when it returns a
/// model. Other threads' console_bridge messages are passed to the handler that was installed.
RobotModel parseUrdf(const std::string& xml, const std::string& source_name,
                     const std::string& base_dir, const UrdfOptions& options = {});

}  // namespace mrmp
