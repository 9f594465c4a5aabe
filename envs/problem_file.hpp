#pragma once
/// \file
/// Robot problems described in YAML files: a workspace, a team of URDF robots with start and
/// goal configurations, and the roadmap to build for each robot type, parsed into a ProblemSpec.

#include <string>

#include "mrmp/envs/problem_spec.hpp"

namespace mrmp {

/// Reads a problem file. Format (relative paths are relative to the file's folder):
/// ```yaml
/// name: warehouse-4
/// workspace:
///   map: maps/room.map                     # a MovingAI map (blocked cells as boxes), or
///   meshes: [{file: warehouse.obj, pose: [x, y, z, yaw], scale: [1, 1, 1]}]
///   bounds: [min_x, min_y, max_x, max_y]   # required with meshes; walls are added around
/// robots:
///   - {name: r0, urdf: robots/disc.urdf, start: [x, y(, yaw)], goal: [x, y(, yaw)]}
/// rotation: true          # SE(2) roadmaps (x, y, yaw); false: R(2), yaw fixed at 0
/// roadmap:
///   kind: prm             # prm | prmstar | lattice
///   vertices: 300         # prm/prmstar: vertices per robot type (starts and goals included)
///   k: 10                 # prm: nearest neighbours
///   max_edge_length: 0    # prm/prmstar: 0 = no limit
///   seed: 1
///   spacing: 0.5          # lattice: distance between lattice points
///   origin: [x, y]        # lattice: position of lattice point (0, 0) (default: bounds' min)
///   speed: 1.0            # distance per timestep: edge durations = ceil(length / speed)
///   angular_speed: 1.0    # radians per timestep
/// edge_check: midpoint    # or swept
/// tolerances: {obstacle: 1e-6, robot: 1e-6}
/// ```
/// Robots with the same URDF file form one robot type and share one roadmap, which contains
/// all their starts and goals (buildSetting, envs/problem.hpp, builds it; motions are checked
/// against obstacles with the conservative swept test). Only parses: throws ParseError naming
/// the file and line for malformed YAML, unknown or repeated keys, repeated robot names, missing
/// files and bad values (not finite, not positive, of the wrong type or for another roadmap
/// kind). The spec records the lines of the roadmap keys, so that the builder's errors (sizes
/// over the budget, an origin beyond the bounds, a start or goal in collision, robots colliding
/// at their starts) name them too. Starts and goals of R2 problems get yaw 0 when given as
/// (x, y); relative paths become paths from the file's folder, URDF paths canonical ones.
ProblemSpec parseProblemFile(const std::string& path);

}  // namespace mrmp
