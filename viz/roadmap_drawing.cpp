#include "mrmp/viz/roadmap_drawing.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace mrmp::viz {
namespace {

struct Segment {
  double line;    // the y of a horizontal segment, the x of a vertical one
  double lo, hi;  // its extent along the line
};

// Merges segments on the same line that overlap or touch; appends their ends to `out`.
void mergeRuns(std::vector<Segment>& s, bool horizontal, std::vector<Point>& out) {
  std::sort(s.begin(), s.end(), [](const Segment& a, const Segment& b) {
    return a.line != b.line ? a.line < b.line : a.lo < b.lo;
  });
  for (std::size_t i = 0; i < s.size();) {
    Segment run = s[i++];
    while (i < s.size() && s[i].line == run.line && s[i].lo <= run.hi + 1e-9) {
      run.hi = std::max(run.hi, s[i++].hi);
    }
    if (horizontal) {
      out.push_back({run.lo, run.line});
      out.push_back({run.hi, run.line});
    } else {
      out.push_back({run.line, run.lo});
      out.push_back({run.line, run.hi});
    }
  }
}

}  // namespace

RoadmapDrawing drawRoadmap(const Roadmap& roadmap, const Frame& frame, std::string label) {
  RoadmapDrawing d;
  d.label = std::move(label);
  const auto n = static_cast<VertexId>(roadmap.numVertices());
  d.vertices.reserve(n);
  for (VertexId v = 0; v < n; ++v) {
    d.vertices.push_back(frame.map(roadmap.config(v)[0], roadmap.config(v)[1]));
  }
  std::vector<Segment> rows, columns;
  std::vector<double> lengths;
  for (VertexId u = 0; u < n; ++u) {
    for (EdgeId e = roadmap.edgesBegin(u); e < roadmap.edgesEnd(u); ++e) {
      const VertexId v = roadmap.target(e);
      if (v <= u) continue;
      ++d.edges;
      const Point a = d.vertices[u], b = d.vertices[v];
      lengths.push_back(std::hypot(b.x - a.x, b.y - a.y));
      if (a.y == b.y) {
        rows.push_back({a.y, std::min(a.x, b.x), std::max(a.x, b.x)});
      } else if (a.x == b.x) {
        columns.push_back({a.x, std::min(a.y, b.y), std::max(a.y, b.y)});
      } else {
        d.segment_ends.push_back(a);
        d.segment_ends.push_back(b);
      }
    }
  }
  mergeRuns(rows, true, d.segment_ends);
  mergeRuns(columns, false, d.segment_ends);
  if (roadmap.lattice()) {
    d.spacing = roadmap.lattice()->spacing;
  } else if (!lengths.empty()) {
    std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
    d.spacing = lengths[lengths.size() / 2];
  }
  return d;
}

}  // namespace mrmp::viz
