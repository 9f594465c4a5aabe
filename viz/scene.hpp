#pragma once
/// \file
/// What a picture or an animation of a plan draws, as plain data in the picture's frame.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "mrmp/conflict.hpp"
#include "mrmp/ids.hpp"

namespace mrmp::viz {

/// A point of the picture's frame.
struct Point {
  double x = 0.0;
  double y = 0.0;
};

/// An axis-aligned rectangle of the picture's frame: [x, x + w] x [y, y + h].
struct Rect {
  double x = 0.0;
  double y = 0.0;
  double w = 0.0;
  double h = 0.0;
};

/// How world coordinates map to the picture's frame (SVG: x right, y down, origin at the top
/// left of the bounds). Grid maps keep their rows downwards (y_up false, cell (0, 0) top left);
/// mesh workspaces are drawn with y upwards.
struct Frame {
  double min_x = 0.0;  ///< world bounds
  double min_y = 0.0;
  double max_x = 1.0;
  double max_y = 1.0;
  bool y_up = false;  ///< world y points up (the picture's y is flipped)

  /// Width of the picture.
  double width() const noexcept { return max_x - min_x; }
  /// Height of the picture.
  double height() const noexcept { return max_y - min_y; }
  /// The picture's point of world point (x, y).
  Point map(double x, double y) const noexcept { return {x - min_x, y_up ? max_y - y : y - min_y}; }
  /// The world point of the picture's point p.
  Point unmap(const Point& p) const noexcept {
    return {p.x + min_x, y_up ? max_y - p.y : p.y + min_y};
  }
  /// The picture's rotation (radians, clockwise on screen) of world yaw `yaw`.
  double mapYaw(double yaw) const noexcept { return y_up ? -yaw : yaw; }
};

/// Static obstacles: rectangles (merged blocked cells) and polygons (projected meshes).
struct Obstacles {
  std::vector<Rect> rects;
  std::vector<std::vector<Point>> polygons;  ///< each counter-clockwise in the world frame
};

/// A roadmap as line segments and vertices, in the picture's frame.
struct RoadmapDrawing {
  std::string label;                ///< robot type, for the legend; may be empty
  std::vector<Point> vertices;      ///< every vertex
  std::vector<Point> segment_ends;  ///< pairs: collinear lattice edges merged into one segment
  std::size_t edges = 0;            ///< undirected edges of the roadmap
  double spacing = 1.0;             ///< typical edge length (lattice spacing, or median length)
};

/// A robot type's outline in its body frame (already in the picture's orientation): the convex
/// hull of its collision geometry projected on the plane.
struct Footprint {
  std::string name;
  std::vector<Point> outline;
  double radius = 0.0;  ///< largest distance of the outline from the body origin
};

/// A pose of the picture's frame: position and rotation (radians, clockwise on screen).
struct Pose {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
};

/// One keyframe of an agent's motion: at `time` it is at configuration `config` (an index into
/// Scene::configs). Between keyframes it moves linearly (the shorter arc in yaw); a keyframe
/// pair at the same configuration is a wait.
struct Keyframe {
  std::uint32_t config = 0;
  Timestep time = 0;
};

/// An agent: its robot type, roadmap and timed motion.
struct AgentTrack {
  std::string name;  ///< "agent 3" or "agent 3 (name)"
  std::uint32_t footprint = 0;
  std::uint32_t roadmap = 0;
  std::vector<Keyframe> keys;  ///< times strictly increasing; the first at time 0
  std::uint32_t start = 0;     ///< config index of the start
  std::uint32_t goal = 0;      ///< config index of the goal
};

/// Two agents colliding, possibly over several consecutive timesteps: from `t0` to `t1`
/// (t0 == t1 for a collision at one integer time only), first at `where` (half way between the
/// two agents at the first colliding instant).
struct ConflictEpisode {
  AgentId a = 0;
  AgentId b = 0;
  ConflictKind first_kind = ConflictKind::Vertex;  ///< kind of the first colliding instant
  double t0 = 0.0;
  double t1 = 0.0;
  Point where;
};

/// Everything a picture of a problem and its plan draws. Coordinates are in the frame's picture
/// coordinates, so writers only scale them.
struct Scene {
  std::string title;
  Frame frame;
  Obstacles obstacles;
  std::vector<RoadmapDrawing> roadmaps;  ///< one per robot type
  std::vector<Footprint> footprints;     ///< one per robot type
  std::vector<Pose> configs;             ///< every configuration the agents visit, shared
  std::vector<AgentTrack> agents;
  std::vector<ConflictEpisode> conflicts;  ///< sorted by t0, then agents
  bool conflicts_truncated = false;        ///< more conflicts than were listed
  Timestep horizon = 0;                    ///< last keyframe time over all agents
};

/// The pose of `agent` at time `t` (clamped to [0, its last keyframe]).
Pose poseAt(const Scene& scene, const AgentTrack& agent, double t);

/// Whether a picture at time `t` shows `conflict`: from half a timestep before it begins to half
/// a timestep after it ends, so that a collision at one integer time stays visible.
inline bool showsConflict(const ConflictEpisode& conflict, double t) noexcept {
  return t >= conflict.t0 - 0.5 && t <= conflict.t1 + 0.5;
}

/// "agent 0 and agent 1 collide at time 3 at (2.5, 0.5)" or "... between times 2 and 4 ...",
/// with the position in world coordinates.
std::string describe(const Scene& scene, const ConflictEpisode& conflict);

}  // namespace mrmp::viz
