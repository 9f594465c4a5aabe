#pragma once
// A tiny roadmap for low-level search tests (core only).

#include <utility>

#include "mrmp/roadmap.hpp"

namespace mrmp::testing {

/// A 2 x 3 grid roadmap (vertex x + 3 y at (x, y)): two equally short routes from 0 to 5, the
/// upper one through 1, the lower one through 4.
inline Roadmap twoRouteGrid() {
  RoadmapBuilder b(ConfigSpace::R2);
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 3; ++x) {
      const double c[2] = {double(x), double(y)};
      b.addVertex(c);
    }
  }
  b.addEdge(0, 1);
  b.addEdge(1, 2);
  b.addEdge(3, 4);
  b.addEdge(4, 5);
  b.addEdge(0, 3);
  b.addEdge(2, 5);
  return std::move(b).build();
}

}  // namespace mrmp::testing
