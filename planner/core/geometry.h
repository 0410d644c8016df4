// SPDX-License-Identifier: MIT
// Points, cells and paths in the map's pixel frame.
//
// Coordinates are continuous pixel units: origin at the image's top-left corner, x to the right,
// y down. Pixel (c, r) covers [c, c+1) x [r, r+1); its centre is (c + 0.5, r + 0.5).
#pragma once

#include <cmath>
#include <compare>
#include <vector>

namespace bd {

struct Point2 {
  double x = 0.0;
  double y = 0.0;

  friend bool operator==(const Point2&, const Point2&) = default;
  Point2 operator+(Point2 o) const { return {x + o.x, y + o.y}; }
  Point2 operator-(Point2 o) const { return {x - o.x, y - o.y}; }
  Point2 operator*(double s) const { return {x * s, y * s}; }
  double norm() const { return std::hypot(x, y); }
};

inline double distance(Point2 a, Point2 b) { return (a - b).norm(); }
inline double dot(Point2 a, Point2 b) { return a.x * b.x + a.y * b.y; }
// The z of the 3-D cross product: > 0 when b turns left of a (counter-clockwise, y up).
inline double cross(Point2 a, Point2 b) { return a.x * b.y - a.y * b.x; }

struct Cell {
  int col = 0;
  int row = 0;

  friend auto operator<=>(const Cell&, const Cell&) = default;
};

// The pixel that contains p.
inline Cell cellOf(Point2 p) {
  return {static_cast<int>(std::floor(p.x)), static_cast<int>(std::floor(p.y))};
}
inline Point2 centreOf(Cell c) { return {c.col + 0.5, c.row + 0.5}; }

using Path = std::vector<Point2>;

// Sum of the segment lengths of a polyline, in pixels.
inline double pathLength(const Path& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += distance(path[i - 1], path[i]);
  return length;
}

}  // namespace bd
