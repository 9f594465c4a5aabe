#pragma once
/// \file
/// Robot collision geometry from URDF descriptions.

#include <string>
#include <vector>

#include "geometry/shape.hpp"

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
/// Throws ParseError naming `source_name` (with the line when known) for malformed XML or a
/// description urdfdom rejects ("malformed URDF"), unsupported geometry, a package or mesh
/// file that cannot be found or read (naming the link and the resolved path), invalid sizes
/// and a robot without any collision geometry. urdfdom reports why it rejects a description
/// through its console_bridge log, which this function leaves as configured.
RobotModel parseUrdf(const std::string& xml, const std::string& source_name,
                     const std::string& base_dir, const UrdfOptions& options = {});

}  // namespace mrmp
