#pragma once
/// \file
/// The places of one robot type, as RoadmapConflictChecker's tables index them (internal): every
/// state (vertex, interior point of an edge at an integer timestep) and every motion over one
/// timestep (wait, edge sub-step) of the type's roadmap, with its poses and its bounding disc.

#include <cstdint>
#include <limits>
#include <vector>

#include "mrmp/conflict_checker.hpp"
#include "mrmp/envs/robot_body.hpp"
#include "mrmp/geometric_model.hpp"
#include "mrmp/termination.hpp"

namespace mrmp::detail {

/// The step named when building the conflict tables is stopped.
inline constexpr const char* kConflictTablesStep = "conflict tables";

/// No state (a motion end whose pose is not exactly a state's).
inline constexpr std::uint32_t kNoState = std::numeric_limits<std::uint32_t>::max();

/// A bounding disc in the plane: centre and radius.
struct Disc {
  double x, y, r;
};

/// One robot type (a roadmap and a body) with its places enumerated.
struct RoadmapPlaces {
  const Roadmap* roadmap = nullptr;
  const RobotBody* body = nullptr;
  /// State indices: vertices, then the interior points of each edge (k = 1..d-1).
  std::vector<std::uint32_t> interior_offset;  // per edge
  /// Motion indices: waits, then the sub-steps of each edge (k = 0..d-1).
  std::vector<std::uint32_t> step_offset;  // per edge
  std::uint32_t num_states = 0, num_motions = 0;
  std::vector<Place> state_place, motion_place;  ///< index -> place
  std::vector<Pose2> state_pose;                 ///< index -> pose
  std::vector<Pose2> motion_from, motion_mid, motion_to;
  /// The state whose pose is exactly a motion's start (end), or kNoState.
  std::vector<std::uint32_t> from_state, to_state;
  /// Bounding discs: the robot's radius about its pose; for motions about the middle of the
  /// step, grown by half the step's travel for swept checks.
  std::vector<Disc> state_disc, motion_disc;

  /// The index of state place p.
  std::uint32_t stateIndex(const Place& p) const {
    return p.atVertex() ? p.vertex : interior_offset[p.edge] + std::uint32_t(p.step - 1);
  }
  /// The index of motion place p.
  std::uint32_t motionIndex(const Place& p) const {
    return p.atVertex() ? p.vertex : step_offset[p.edge] + std::uint32_t(p.step);
  }
};

/// Fills in the places of `t` (whose roadmap and body are set) for the edge check `edge_check`.
/// Throws Interrupted when `termination` (may be null) says stop.
void enumeratePlaces(RoadmapPlaces& t, EdgeCheck edge_check, const Termination* termination);

}  // namespace mrmp::detail
