#pragma once
// A tiny corridor roadmap for low-level search tests (core only).

#include <utility>

#include "mrmp/roadmap.hpp"

namespace mrmp::testing {

/// A corridor 0 - 1 - 2 - 3 - 4 with a side pocket 5 hanging off 2, unit edges; with
/// `shortcut`, also an edge 0 - 4 of duration 6 (longer than the corridor).
inline Roadmap pocketCorridor(bool shortcut) {
  RoadmapBuilder b(ConfigSpace::R2);
  for (int i = 0; i < 6; ++i) {
    const double c[2] = {double(i < 5 ? i : 2), i < 5 ? 0.0 : 1.0};
    b.addVertex(c);
  }
  for (VertexId i = 0; i + 1 < 5; ++i) b.addEdge(i, i + 1);
  b.addEdge(2, 5);
  if (shortcut) b.addEdge(0, 4, 6);
  return std::move(b).build();
}

}  // namespace mrmp::testing
