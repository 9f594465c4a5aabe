#pragma once
/// \file
/// Paths, solutions and the places an agent occupies over time.

#include <vector>

#include "mrmp/ids.hpp"
#include "mrmp/roadmap.hpp"

namespace mrmp {

/// Where an agent is at an integer time, or what it does during one unit interval.
///
/// At an integer time t: with edge == kNoEdge the agent is at `vertex`; otherwise it is inside
/// `edge`, `step` timesteps after entering it (0 < step < duration).
/// Over an interval [t, t+1]: with edge == kNoEdge the agent waits at `vertex`; otherwise it
/// traverses sub-step `step` (0 <= step < duration) of `edge`.
/// For places on an edge, `vertex` is the edge's source.
struct Place {
  VertexId vertex = kNoVertex;
  EdgeId edge = kNoEdge;
  Timestep step = 0;

  /// Whether this place is a vertex (or a wait at one).
  bool atVertex() const noexcept { return edge == kNoEdge; }
  friend bool operator==(const Place& a, const Place& b) noexcept {
    return a.vertex == b.vertex && a.edge == b.edge && a.step == b.step;
  }
  friend bool operator!=(const Place& a, const Place& b) noexcept { return !(a == b); }
};

/// The place at a vertex.
inline Place vertexPlace(VertexId v) noexcept { return Place{v, kNoEdge, 0}; }

/// One entry of a path: the agent is at `vertex` at `time`.
struct PathStep {
  VertexId vertex = kNoVertex;
  Timestep time = 0;
  friend bool operator==(const PathStep& a, const PathStep& b) noexcept {
    return a.vertex == b.vertex && a.time == b.time;
  }
};

/// A path: the vertices an agent is at, with their times.
///
/// steps[0] is the start at time 0. Between consecutive steps the agent either waits
/// (same vertex, time + 1) or traverses the edge between them (time + its duration).
/// After its last step the agent stays at that vertex forever.
using Path = std::vector<PathStep>;

/// One path per agent, indexed by AgentId.
using Solution = std::vector<Path>;

/// Arrival time at the last vertex: the time of the first step of the trailing waits.
Timestep arrivalTime(const Path& path) noexcept;
/// Time of the last step (arrivalTime plus trailing waits).
inline Timestep endTime(const Path& path) noexcept { return path.empty() ? 0 : path.back().time; }
/// Removes trailing waits.
void trimTrailingWaits(Path& path);
/// Sum of arrival times.
long long sumOfCosts(const Solution& solution) noexcept;
/// Largest arrival time.
Timestep makespan(const Solution& solution) noexcept;

/// Expands a path into what the agent does at every time 0..horizon.
///
/// states[t] is the agent's place at integer time t; motions[t] what it does over [t, t+1].
/// After the path ends the agent stays at its last vertex. Throws std::invalid_argument when a
/// move between two steps is neither a wait nor an edge of `roadmap` with the right duration.
void expandPath(const Roadmap& roadmap, const Path& path, Timestep horizon,
                std::vector<Place>& states, std::vector<Place>& motions);

/// Sequential reader of a path's places; cheaper than expandPath for a single pass.
class PathCursor {
 public:
  /// Reads `path` on `roadmap`; the path must be well formed.
  PathCursor(const Roadmap& roadmap, const Path& path) noexcept
      : roadmap_(&roadmap), path_(&path) {}
  /// Place at integer time t. Times must not decrease between calls.
  Place stateAt(Timestep t) noexcept;
  /// Place over [t, t+1]. Times must not decrease between calls.
  Place motionAt(Timestep t) noexcept;

 private:
  void advance(Timestep t) noexcept;
  const Roadmap* roadmap_;
  const Path* path_;
  std::size_t i_ = 0;  // path_[i_].time <= t < path_[i_+1].time
};

}  // namespace mrmp
