// SPDX-License-Identifier: MIT
#include "planner/bulldozer/detour_window.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bd {
namespace {

CellWindow grown(CellWindow w, int m) {
  return CellWindow{w.x0 - m, w.y0 - m, w.x1 + m, w.y1 + m};
}

long area(const CellWindow& w) {
  return long(w.x1 - w.x0) * long(w.y1 - w.y0);
}

}  // namespace

double costBoundOutside(const CellWindow& w, int width, int height, Point2 s, Point2 t) {
  double bound = std::numeric_limits<double>::infinity();
  auto viaVertical = [&](double x) { return distance(s, {2 * x - t.x, t.y}); };
  auto viaHorizontal = [&](double y) { return distance(s, {t.x, 2 * y - t.y}); };
  if (w.x0 > 0)
    bound = std::min(bound, viaVertical(w.x0 - 0.5));
  if (w.x1 < width)
    bound = std::min(bound, viaVertical(w.x1 + 0.5));
  if (w.y0 > 0)
    bound = std::min(bound, viaHorizontal(w.y0 - 0.5));
  if (w.y1 < height)
    bound = std::min(bound, viaHorizontal(w.y1 + 0.5));
  return bound;
}

DetourWindows::DetourWindows(const BlockGrid::Rect& ra, const BlockGrid::Rect& rb, int margin,
                             int width, int height)
    : m_margin(margin), m_width(width), m_height(height) {
  m_window = clip(grown({std::min(ra.x0, rb.x0), std::min(ra.y0, rb.y0), std::max(ra.x1, rb.x1),
                         std::max(ra.y1, rb.y1)},
                        m_margin));
}

CellWindow DetourWindows::clip(CellWindow w) const {
  return CellWindow{std::max(0, w.x0), std::max(0, w.y0), std::min(m_width, w.x1),
                    std::min(m_height, w.y1)};
}

void DetourWindows::grow(bool found, double foundCost, Point2 sa, Point2 sb) {
  // The margin doubled; when a path of cost c was found, at most the box of the ellipse
  // |q - a| + |q - b| <= c (plus 2 px), where a shorter path leaving the window would lie: the
  // smaller of the two that takes in more than the window. With the clearance weights c is far
  // above the Euclidean length and the ellipse covers the map, while the search's own bound on
  // leaving (grid_dijkstra.cpp) is usually met a little further out.
  m_margin *= 2;
  const CellWindow doubled = clip(grown(m_window, m_margin));
  CellWindow next = doubled;
  if (found) {
    const double semiMajor = foundCost / 2, half = distance(sa, sb) / 2;
    const double semiMinor = std::sqrt(std::max(0.0, semiMajor * semiMajor - half * half));
    const Point2 u = half > 0 ? (sb - sa) * (0.5 / half) : Point2{1, 0};
    const double ex = std::hypot(semiMajor * u.x, semiMinor * u.y) + 2;
    const double ey = std::hypot(semiMajor * u.y, semiMinor * u.x) + 2;
    const Point2 m = (sa + sb) * 0.5;
    const CellWindow ellipse =
        clip({std::min(m_window.x0, static_cast<int>(std::floor(m.x - ex))),
              std::min(m_window.y0, static_cast<int>(std::floor(m.y - ey))),
              std::max(m_window.x1, static_cast<int>(std::ceil(m.x + ex)) + 1),
              std::max(m_window.y1, static_cast<int>(std::ceil(m.y + ey)) + 1)});
    if (!(ellipse == m_window) && area(ellipse) < area(doubled))
      next = ellipse;
  }
  m_window = next;
}

}  // namespace bd
