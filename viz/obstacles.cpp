#include "mrmp/viz/obstacles.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "mrmp/geometry/mesh_loader.hpp"
#include "mrmp/viz/convex_hull.hpp"

namespace mrmp::viz {
namespace {

Rect mapRect(const Frame& f, double x0, double y0, double x1, double y1) {
  const Point a = f.map(x0, y0);
  const Point b = f.map(x1, y1);
  return {std::min(a.x, b.x), std::min(a.y, b.y), std::abs(b.x - a.x), std::abs(b.y - a.y)};
}

struct UnionFind {
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  std::size_t find(std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void join(std::size_t a, std::size_t b) { parent[find(a)] = find(b); }
  std::vector<std::size_t> parent;
};

bool insideTriangle(const Point& p, const Point& a, const Point& b, const Point& c) {
  auto side = [&p](const Point& u, const Point& v) {
    return (v.x - u.x) * (p.y - u.y) - (v.y - u.y) * (p.x - u.x);
  };
  const double d1 = side(a, b), d2 = side(b, c), d3 = side(c, a);
  const double eps = 1e-12;
  const bool neg = d1 < -eps || d2 < -eps || d3 < -eps;
  const bool pos = d1 > eps || d2 > eps || d3 > eps;
  return !(neg && pos);
}

// Whether the triangles (world xy) cover `hull`: sampled on a grid of points strictly inside.
bool coversHull(const std::vector<std::array<Point, 3>>& triangles,
                const std::vector<Point>& hull) {
  double x0 = hull[0].x, x1 = x0, y0 = hull[0].y, y1 = y0;
  for (const Point& p : hull) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  constexpr int kSamples = 24;
  for (int i = 0; i < kSamples; ++i) {
    for (int j = 0; j < kSamples; ++j) {
      const Point p{x0 + (x1 - x0) * (i + 0.5) / kSamples, y0 + (y1 - y0) * (j + 0.5) / kSamples};
      bool in_hull = true;
      for (std::size_t k = 0; k < hull.size() && in_hull; ++k) {
        const Point& u = hull[k];
        const Point& v = hull[(k + 1) % hull.size()];
        in_hull = (v.x - u.x) * (p.y - u.y) - (v.y - u.y) * (p.x - u.x) >= 0;
      }
      if (!in_hull) continue;
      const bool covered = std::any_of(triangles.begin(), triangles.end(), [&](const auto& t) {
        return insideTriangle(p, t[0], t[1], t[2]);
      });
      if (!covered) return false;
    }
  }
  return true;
}

std::vector<Point> toFrame(const Frame& f, std::vector<Point> polygon) {
  for (Point& p : polygon) p = f.map(p.x, p.y);
  return polygon;
}

void addMesh(const PlacedMesh& m, const Frame& frame, Obstacles& out) {
  if (!m.mesh) return;
  const TriangleMesh& mesh = *m.mesh;
  std::vector<Point> xy(mesh.vertices.size());
  for (std::size_t i = 0; i < xy.size(); ++i) {
    const Eigen::Vector3d p = m.pose * mesh.vertices[i].cwiseProduct(m.scale);
    xy[i] = {p.x(), p.y()};
  }
  UnionFind parts(xy.size());
  for (const auto& t : mesh.triangles) {
    parts.join(std::size_t(t[0]), std::size_t(t[1]));
    parts.join(std::size_t(t[1]), std::size_t(t[2]));
  }
  std::vector<std::size_t> roots;
  for (const auto& t : mesh.triangles) roots.push_back(parts.find(std::size_t(t[0])));
  std::vector<std::size_t> order(mesh.triangles.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return roots[a] < roots[b]; });
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    std::vector<std::array<Point, 3>> triangles;
    std::vector<Point> points;
    for (; j < order.size() && roots[order[j]] == roots[order[i]]; ++j) {
      const auto& t = mesh.triangles[order[j]];
      std::array<Point, 3> tri{xy[t[0]], xy[t[1]], xy[t[2]]};
      std::vector<Point> poly(tri.begin(), tri.end());
      const double area = signedArea(poly);
      if (std::abs(area) < 1e-12) continue;  // seen edge-on: a vertical face
      if (area < 0) std::swap(tri[1], tri[2]);
      triangles.push_back(tri);
      points.insert(points.end(), tri.begin(), tri.end());
    }
    i = j;
    if (triangles.empty()) continue;
    const std::vector<Point> hull = convexHull(points);
    if (hull.size() >= 3 && coversHull(triangles, hull)) {
      out.polygons.push_back(toFrame(frame, hull));
      continue;
    }
    for (const auto& t : triangles) {
      out.polygons.push_back(toFrame(frame, std::vector<Point>(t.begin(), t.end())));
    }
  }
}

}  // namespace

Obstacles gridObstacles(const GridMap& map, const Frame& frame) {
  Obstacles out;
  struct Open {
    int x0, x1, y0;
  };
  std::vector<Open> open, next;  // runs of the previous row, by x0
  auto close = [&](const Open& r, int y1) {
    out.rects.push_back(mapRect(frame, r.x0, r.y0, r.x1, y1));
  };
  for (int y = 0; y <= map.height(); ++y) {
    next.clear();
    std::size_t k = 0;
    for (int x = 0; y < map.height() && x < map.width();) {
      if (!map.blocked(x, y)) {
        ++x;
        continue;
      }
      int x1 = x;
      while (x1 < map.width() && map.blocked(x1, y)) ++x1;
      while (k < open.size() && open[k].x0 < x) close(open[k++], y);
      if (k < open.size() && open[k].x0 == x && open[k].x1 == x1) {
        next.push_back(open[k++]);
      } else {
        next.push_back({x, x1, y});
      }
      x = x1;
    }
    while (k < open.size()) close(open[k++], y);
    open.swap(next);
  }
  return out;
}

Obstacles meshObstacles(const std::vector<PlacedMesh>& meshes, const Frame& frame) {
  Obstacles out;
  for (const PlacedMesh& m : meshes) addMesh(m, frame, out);
  return out;
}

WorkspaceDrawing workspaceDrawing(const ProblemSetting& setting) {
  const Workspace& w = setting.workspace;
  WorkspaceDrawing d;
  d.frame = Frame{w.min_x, w.min_y, w.max_x, w.max_y, setting.map == nullptr};
  if (setting.map) {
    d.obstacles = gridObstacles(*setting.map, d.frame);
    return d;
  }
  std::vector<PlacedMesh> meshes;
  std::map<std::string, std::shared_ptr<const TriangleMesh>> loaded;
  for (const MeshObstacle& m : setting.spec.workspace.meshes) {
    auto& mesh = loaded[m.file];
    if (!mesh) mesh = loadMesh(m.file);
    meshes.push_back({mesh, m.pose, m.scale});
  }
  d.obstacles = meshObstacles(meshes, d.frame);
  return d;
}

}  // namespace mrmp::viz
