#pragma once
/// \file
/// Convex hulls of planar point sets.

#include <vector>

#include "mrmp/viz/scene.hpp"

namespace mrmp::viz {

/// The convex hull of `points`, counter-clockwise (x right, y up), without collinear points;
/// fewer than three points when they are all collinear (or fewer than three are given).
std::vector<Point> convexHull(std::vector<Point> points);

/// Signed area of a polygon: positive when counter-clockwise (x right, y up).
double signedArea(const std::vector<Point>& polygon) noexcept;

}  // namespace mrmp::viz
