#include "mrmp/envs/problem_spec.hpp"

namespace mrmp {

std::string toString(RoadmapKind kind) {
  switch (kind) {
    case RoadmapKind::Grid:
      return "grid";
    case RoadmapKind::Prm:
      return "prm";
    case RoadmapKind::PrmStar:
      return "prmstar";
    case RoadmapKind::Lattice:
      return "lattice";
  }
  return "?";
}

bool operator==(const RoadmapSpec& a, const RoadmapSpec& b) {
  return a.kind == b.kind && a.resolution == b.resolution && a.footprint == b.footprint &&
         a.vertices == b.vertices && a.k == b.k && a.max_edge_length == b.max_edge_length &&
         a.seed == b.seed && a.spacing == b.spacing && a.origin == b.origin && a.speed == b.speed &&
         a.angular_speed == b.angular_speed;
}

namespace {

bool sameMesh(const MeshObstacle& a, const MeshObstacle& b) {
  return a.file == b.file && a.pose.matrix() == b.pose.matrix() && a.scale == b.scale;
}

}  // namespace

bool operator==(const WorkspaceSpec& a, const WorkspaceSpec& b) {
  if (a.map_file != b.map_file || a.map != b.map || a.meshes.size() != b.meshes.size()) {
    return false;
  }
  for (std::size_t i = 0; i < a.meshes.size(); ++i) {
    if (!sameMesh(a.meshes[i], b.meshes[i])) return false;
  }
  const WorkspaceBounds &x = a.bounds, &y = b.bounds;
  return x.min_x == y.min_x && x.min_y == y.min_y && x.max_x == y.max_x && x.max_y == y.max_y &&
         x.walls == y.walls && x.wall_thickness == y.wall_thickness;
}

bool operator==(const RobotSpec& a, const RobotSpec& b) {
  return a.urdf == b.urdf && (!a.urdf.empty() || a.footprint == b.footprint);
}

bool operator==(const AgentSpec& a, const AgentSpec& b) {
  return a.name == b.name && a.robot == b.robot && a.start == b.start && a.goal == b.goal;
}

bool operator==(const ProblemSpec& a, const ProblemSpec& b) {
  return a.name == b.name && a.workspace == b.workspace && a.agents == b.agents &&
         a.rotation == b.rotation && a.roadmap == b.roadmap && a.edge_check == b.edge_check &&
         a.tolerances.obstacle == b.tolerances.obstacle && a.tolerances.robot == b.tolerances.robot;
}

}  // namespace mrmp
