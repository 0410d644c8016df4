// SPDX-License-Identifier: MIT
// The templated grid traversal behind line_of_sight.h (included from there only).
#pragma once

#include <cmath>
#include <cstdlib>

#include "planner/core/geometry.h"

namespace bd {

namespace los_detail {

// The pixel index a coordinate lies in, seen just after leaving it in direction `dir`
// (a coordinate exactly on a border belongs to the pixel the segment enters).
inline int cellAfter(double v, double dir) {
  const double f = std::floor(v);
  return (dir < 0.0 && f == v) ? static_cast<int>(f) - 1 : static_cast<int>(f);
}
// ... and just before arriving at it, moving in direction `dir`.
inline int cellBefore(double v, double dir) {
  const double f = std::floor(v);
  return (dir > 0.0 && f == v) ? static_cast<int>(f) - 1 : static_cast<int>(f);
}
inline bool isInteger(double v) {
  return std::floor(v) == v;
}

}  // namespace los_detail

template <typename Visit>
bool forEachSegmentCell(Point2 a, Point2 b, Visit&& visit) {
  using namespace los_detail;
  if (!visit(cellOf(a)))
    return false;
  if (!(b == a) && !visit(cellOf(b)))
    return false;
  const double dx = b.x - a.x, dy = b.y - a.y;
  if (dx == 0.0 && dy == 0.0)
    return true;
  const int sx = dx > 0.0 ? 1 : (dx < 0.0 ? -1 : 0);
  const int sy = dy > 0.0 ? 1 : (dy < 0.0 ? -1 : 0);
  // Running exactly along a grid line: the pixels on the other side are touched too.
  const bool alongVertical = sx == 0 && isInteger(a.x);
  const bool alongHorizontal = sy == 0 && isInteger(a.y);

  int c = cellAfter(a.x, dx), r = cellAfter(a.y, dy);
  const int endC = cellBefore(b.x, dx), endR = cellBefore(b.y, dy);
  auto visitWithSides = [&](int col, int row) {
    if (!visit(Cell{col, row}))
      return false;
    if (alongVertical && !visit(Cell{col - 1, row}))
      return false;
    if (alongHorizontal && !visit(Cell{col, row - 1}))
      return false;
    return true;
  };
  if (!visitWithSides(c, r))
    return false;
  // Leaving a start point that lies on a grid vertex into the pixel diagonal to its own pixel
  // passes through that vertex: both side pixels count (and likewise arriving at the end point).
  auto diagonalStep = [&](Cell from, Cell to) {
    if (from.col == to.col || from.row == to.row)
      return true;
    return visit(Cell{to.col, from.row}) && visit(Cell{from.col, to.row});
  };
  if (!diagonalStep(cellOf(a), Cell{c, r}) || !diagonalStep(cellOf(b), Cell{endC, endR}))
    return false;
  const double adx = std::abs(dx), ady = std::abs(dy);
  // At most |endC - c| + |endR - r| steps; the guard protects against rounding surprises.
  int guard = std::abs(endC - c) + std::abs(endR - r) + 2;
  while ((c != endC || r != endR) && guard-- > 0) {
    // Next vertical border x = xb and horizontal border y = yb in the direction of travel.
    // Compare the crossing parameters (xb - ax)/dx and (yb - ay)/dy without dividing.
    double tx = 0.0, ty = 0.0;  // scaled by |dx|*|dy|
    const bool hasX = sx != 0 && c != endC;
    const bool hasY = sy != 0 && r != endR;
    if (hasX)
      tx = std::abs((sx > 0 ? c + 1 : c) - a.x) * ady;
    if (hasY)
      ty = std::abs((sy > 0 ? r + 1 : r) - a.y) * adx;
    if (hasX && hasY && tx == ty) {
      // Exactly through a vertex strictly inside the segment: all four pixels around it.
      if (!visit(Cell{c + sx, r}) || !visit(Cell{c, r + sy}))
        return false;
      c += sx;
      r += sy;
    } else if (hasX && (!hasY || tx < ty)) {
      c += sx;
    } else {
      r += sy;
    }
    if (!visitWithSides(c, r))
      return false;
  }
  return true;
}

}  // namespace bd
