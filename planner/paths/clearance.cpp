// SPDX-License-Identifier: MIT
#include "planner/paths/clearance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "planner/map/distance_field.h"
#include "planner/paths/line_of_sight.h"

namespace bd {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Distance from p to the closed square [c, c+1] x [r, r+1].
double distanceToSquare(Point2 p, int c, int r) {
  const double dx = std::max({c - p.x, 0.0, p.x - (c + 1)});
  const double dy = std::max({r - p.y, 0.0, p.y - (r + 1)});
  return std::hypot(dx, dy);
}

}  // namespace

ClearanceField::ClearanceField(const OccupancyGrid& map)
    : m_blocked(map.width(), map.height(), 0), m_pixel(map.width(), map.height(), 0.f) {
  for (int r = 0; r < map.height(); ++r)
    for (int c = 0; c < map.width(); ++c) {
      m_blocked(c, r) = map.isFree(c, r) ? 0 : 1;
      m_anyBlocked = m_anyBlocked || m_blocked(c, r);
    }
  const Grid2D<double> squared = squaredSquareDistance(map);
  for (std::size_t i = 0; i < squared.data().size(); ++i)
    m_pixel.data()[i] = m_anyBlocked ? static_cast<float>(std::sqrt(squared.data()[i]))
                                     : std::numeric_limits<float>::infinity();
}

double ClearanceField::ofPixel(Cell c) const {
  return m_pixel.inBounds(c) ? m_pixel(c) : 0.0;
}

double ClearanceField::at(Point2 p, double cap) const {
  const Cell cell = cellOf(p);
  if (!m_pixel.inBounds(cell) || m_blocked(cell))
    return 0.0;
  if (!m_anyBlocked)
    return kInf;
  if (m_pixel(cell) >= cap)
    return m_pixel(cell);
  // The nearest obstacle square is at most ofPixel + sqrt(2) from p (the pixel's diameter), so
  // its pixel lies within this box.
  const int k = static_cast<int>(std::ceil(m_pixel(cell) + 1.5)) + 1;
  double best = kInf;
  const int r0 = std::max(0, cell.row - k), r1 = std::min(height() - 1, cell.row + k);
  const int c0 = std::max(0, cell.col - k), c1 = std::min(width() - 1, cell.col + k);
  for (int r = r0; r <= r1; ++r)
    for (int c = c0; c <= c1; ++c)
      if (m_blocked(c, r))
        best = std::min(best, distanceToSquare(p, c, r));
  return best;
}

double ClearanceField::ofSegment(Point2 a, Point2 b) const {
  double lowest = kInf;
  forEachSegmentCell(a, b, [&](Cell c) {
    lowest = std::min(lowest, ofPixel(c));
    return true;
  });
  return lowest;
}

ClearanceField::Lowest ClearanceField::lowestAlong(const Path& path, double step) const {
  Lowest lowest{kInf, path.empty() ? Point2{} : path.front()};
  if (path.empty())
    return lowest;
  // Every sample with its pixel's clearance, a lower bound of its own: exact distances are
  // computed from the lowest bound up, until no bound is below the best found.
  std::vector<std::pair<double, Point2>> samples;
  for (std::size_t i = 0; i < path.size(); ++i) {
    samples.push_back({ofPixel(path[i]), path[i]});
    if (i + 1 == path.size())
      break;
    const int n = static_cast<int>(std::ceil(distance(path[i], path[i + 1]) / step));
    for (int k = 1; k < n; ++k) {
      const Point2 p = path[i] + (path[i + 1] - path[i]) * (double(k) / n);
      samples.push_back({ofPixel(p), p});
    }
  }
  std::stable_sort(samples.begin(), samples.end(),
                   [](const auto& x, const auto& y) { return x.first < y.first; });
  for (const auto& [bound, p] : samples) {
    if (bound >= lowest.px)
      break;
    const double d = at(p);
    if (d < lowest.px)
      lowest = {d, p};
  }
  return lowest;
}

}  // namespace bd
