// SPDX-License-Identifier: MIT
// The windows a detour's Dijkstra search runs in: the first around the two blocks, the next ones
// growing until no path leaving the window could be shorter than the one found, so the detour
// does not depend on the first window's size.
#pragma once

#include "planner/blocks/block_grid.h"
#include "planner/core/geometry.h"
#include "planner/paths/grid_dijkstra.h"

namespace bd {

// A lower bound on the cost of any path from s to t that leaves the window: the shortest way from
// s to t touching a line just outside one of the window's sides (reflection of t across it),
// Euclidean, so below the 8-connected cost. Infinity when the window is the whole map.
double costBoundOutside(const CellWindow& w, int width, int height, Point2 s, Point2 t);

class DetourWindows {
 public:
  // The first window: the bounding box of blocks ra and rb grown by `margin` px, on the map.
  DetourWindows(const BlockGrid::Rect& ra, const BlockGrid::Rect& rb, int margin, int width,
                int height);
  const CellWindow& window() const { return m_window; }
  bool whole() const { return m_window == CellWindow{0, 0, m_width, m_height}; }
  // After a search from sa to sb that found nothing or a path of `foundCost` that a path leaving
  // the window might beat: the margin doubled, or the box of the ellipse such a path lies in (when
  // found) if that is smaller.
  void grow(bool found, double foundCost, Point2 sa, Point2 sb);

 private:
  CellWindow clip(CellWindow w) const;
  CellWindow m_window;
  int m_margin;
  int m_width, m_height;
};

}  // namespace bd
