// SPDX-License-Identifier: MIT
#include "tests/support/path_checks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <queue>
#include <vector>

#include "planner/paths/line_of_sight.h"

namespace bd::test {

namespace {

std::string where(Point2 p) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.4f, %.4f) in pixel (%d, %d)", p.x, p.y, cellOf(p).col,
                cellOf(p).row);
  return text;
}

// Between two close samples p and q: every pixel the segment p-q crosses must be free.
std::optional<std::string> checkTransition(const OccupancyGrid& map, Point2 p, Point2 q,
                                           int depth = 0) {
  const Cell a = cellOf(p), b = cellOf(q);
  if (std::abs(a.col - b.col) + std::abs(a.row - b.row) <= 1)
    return std::nullopt;
  if (depth > 60 || distance(p, q) < 1e-9) {
    // Through (or within 1e-9 px of) a vertex: both side pixels count.
    for (Cell side : {Cell{a.col, b.row}, Cell{b.col, a.row}})
      if (!map.isFree(side))
        return "squeezes past the corner of blocked pixel (" + std::to_string(side.col) + ", " +
               std::to_string(side.row) + ") near " + where(p);
    return std::nullopt;
  }
  const Point2 m = (p + q) * 0.5;
  if (!map.isFree(m))
    return "sample " + where(m) + " is blocked";
  if (auto e = checkTransition(map, p, m, depth + 1))
    return e;
  return checkTransition(map, m, q, depth + 1);
}

}  // namespace

std::optional<std::string> findCollision(const OccupancyGrid& map, const Path& path, double step) {
  if (path.empty())
    return "the path is empty";
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (!map.isFree(path[i]))
      return "waypoint " + std::to_string(i) + " " + where(path[i]) + " is blocked";
    if (i + 1 == path.size())
      break;
    const Point2 a = path[i], b = path[i + 1];
    const int n = std::max(1, static_cast<int>(std::ceil(distance(a, b) / step)));
    Point2 prev = a;
    for (int k = 1; k <= n; ++k) {
      const Point2 p = k == n ? b : a + (b - a) * (double(k) / n);
      if (!map.isFree(p))
        return "segment " + std::to_string(i) + " sample " + where(p) + " is blocked";
      if (auto e = checkTransition(map, prev, p))
        return "segment " + std::to_string(i) + ": " + *e;
      prev = p;
    }
  }
  return std::nullopt;
}

static double squareToSquareDistance(int dc, int dr) {
  return std::hypot(std::max(std::abs(dc) - 1, 0), std::max(std::abs(dr) - 1, 0));
}

OccupancyGrid inflateBruteForce(const OccupancyGrid& map, double radiusPx, bool fromUnknown) {
  OccupancyGrid out = map;
  if (radiusPx <= 0)
    return out;
  const int reach = static_cast<int>(std::ceil(radiusPx)) + 1;
  for (int r = 0; r < map.height(); ++r)
    for (int c = 0; c < map.width(); ++c) {
      if (!map.isFree(c, r))
        continue;
      bool near = false;
      for (int dr = -reach; dr <= reach && !near; ++dr)
        for (int dc = -reach; dc <= reach && !near; ++dc) {
          if (!map.inBounds(c + dc, r + dr))
            continue;
          const CellState s = map.state(c + dc, r + dr);
          const bool blocked = s == CellState::Occupied || (fromUnknown && s == CellState::Unknown);
          near = blocked && squareToSquareDistance(dc, dr) < radiusPx * (1 - 1e-9);
        }
      if (near)
        out.setState(c, r, CellState::Occupied);
    }
  return out;
}

double distanceToObstacleSquares(const OccupancyGrid& map, Point2 p, double reachPx) {
  if (!map.isFree(p))
    return 0.0;
  double best = std::numeric_limits<double>::infinity();
  const int k = static_cast<int>(std::ceil(reachPx)) + 1;
  const Cell at = cellOf(p);
  for (int r = std::max(0, at.row - k); r <= std::min(map.height() - 1, at.row + k); ++r)
    for (int c = std::max(0, at.col - k); c <= std::min(map.width() - 1, at.col + k); ++c) {
      if (map.isFree(c, r))
        continue;
      // The nearest point of the square [c, c+1] x [r, r+1] is p clamped into it.
      const double nx = std::clamp(p.x, double(c), double(c + 1));
      const double ny = std::clamp(p.y, double(r), double(r + 1));
      best = std::min(best, std::hypot(p.x - nx, p.y - ny));
    }
  return best;
}

std::optional<std::string> findClearanceBelow(const OccupancyGrid& map, const Path& path,
                                              double minimumPx, double step) {
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Point2 a = path[i], b = path[i + 1];
    const int n = std::max(1, static_cast<int>(std::ceil(distance(a, b) / step)));
    for (int k = 0; k <= n; ++k) {
      const Point2 p = a + (b - a) * (double(k) / n);
      const double d = distanceToObstacleSquares(map, p, minimumPx + 1);
      if (d < minimumPx)
        return "segment " + std::to_string(i) + " sample (" + std::to_string(p.x) + ", " +
               std::to_string(p.y) + ") is " + std::to_string(d) + " px from an obstacle, below " +
               std::to_string(minimumPx);
    }
  }
  return std::nullopt;
}

bool reachable(const OccupancyGrid& map, Point2 a, Point2 b) {
  const Cell s = cellOf(a), t = cellOf(b);
  if (!map.isFree(s) || !map.isFree(t))
    return false;
  std::vector<char> seen(static_cast<std::size_t>(map.width()) * map.height(), 0);
  std::queue<Cell> open;
  open.push(s);
  seen[static_cast<std::size_t>(s.row) * map.width() + s.col] = 1;
  while (!open.empty()) {
    const Cell c = open.front();
    open.pop();
    if (c == t)
      return true;
    for (Cell n : {Cell{c.col + 1, c.row}, Cell{c.col - 1, c.row}, Cell{c.col, c.row + 1},
                   Cell{c.col, c.row - 1}}) {
      if (!map.isFree(n))
        continue;
      char& f = seen[static_cast<std::size_t>(n.row) * map.width() + n.col];
      if (f)
        continue;
      f = 1;
      open.push(n);
    }
  }
  return false;
}

std::optional<double> anyAngleReferenceLength(const OccupancyGrid& map, Point2 a, Point2 b) {
  const Cell s = cellOf(a), t = cellOf(b);
  if (!map.isFree(s) || !map.isFree(t))
    return std::nullopt;
  const int w = map.width(), h = map.height();
  std::vector<double> dist(static_cast<std::size_t>(w) * h,
                           std::numeric_limits<double>::infinity());
  std::vector<int> parent(dist.size(), -1);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  const int si = s.row * w + s.col, ti = t.row * w + t.col;
  dist[si] = 0;
  open.push({0, si});
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > dist[i])
      continue;
    if (i == ti)
      break;
    const int c = i % w, r = i / w;
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        if (!dc && !dr)
          continue;
        if (!map.isFree(c + dc, r + dr))
          continue;
        if (dc && dr && (!map.isFree(c + dc, r) || !map.isFree(c, r + dr)))
          continue;
        const int j = (r + dr) * w + c + dc;
        const double nd = d + std::hypot(dc, dr);
        if (nd < dist[j]) {
          dist[j] = nd;
          parent[j] = i;
          open.push({nd, j});
        }
      }
  }
  if (!std::isfinite(dist[ti]))
    return std::nullopt;
  std::vector<int> cells;
  for (int i = ti; i != -1; i = parent[i])
    cells.push_back(i);
  std::reverse(cells.begin(), cells.end());
  Path path{a};
  for (std::size_t k = 1; k + 1 < cells.size(); ++k)
    path.push_back({cells[k] % w + 0.5, cells[k] / w + 0.5});
  path.push_back(b);
  // Greedy string pulling: from each kept point, advance while the next point is in sight.
  Path pulled{path.front()};
  std::size_t i = 0;
  while (i + 1 < path.size()) {
    std::size_t j = i + 1;
    while (j + 1 < path.size() && segmentFree(map, path[i], path[j + 1]))
      ++j;
    pulled.push_back(path[j]);
    i = j;
  }
  return pathLength(pulled);
}

}  // namespace bd::test
