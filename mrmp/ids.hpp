#pragma once
/// \file
/// Identifier types shared by every module.

#include <cstdint>
#include <limits>

namespace mrmp {

/// Index of an agent in an Instance (0-based).
using AgentId = std::uint32_t;
/// Index of a vertex in a Roadmap.
using VertexId = std::uint32_t;
/// Index of a directed edge in a Roadmap (edges are stored in both directions).
using EdgeId = std::uint32_t;
/// A discrete time: the number of unit timesteps since the start.
using Timestep = std::int32_t;

/// Marks "no vertex".
inline constexpr VertexId kNoVertex = std::numeric_limits<VertexId>::max();
/// Marks "no edge" (a wait, or a state at a vertex).
inline constexpr EdgeId kNoEdge = std::numeric_limits<EdgeId>::max();
/// A time later than any plan.
inline constexpr Timestep kNever = std::numeric_limits<Timestep>::max();

}  // namespace mrmp
