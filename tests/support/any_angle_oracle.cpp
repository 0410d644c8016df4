// SPDX-License-Identifier: MIT
#include "tests/support/any_angle_oracle.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <vector>

namespace bd::test {
namespace {

bool blockedPixel(const OccupancyGrid& map, long c, long r) {
  return !map.isFree(static_cast<int>(c), static_cast<int>(r));
}

bool isWhole(double v, double tol) { return std::abs(v - std::round(v)) <= tol; }

// Along the vertical grid line x = X from y0 to y1 (y0 < y1): every stretch needs a free pixel on
// one side at least, every vertex strictly inside must not be a pinch across the line's way.
bool clearAlongVertical(const OccupancyGrid& map, long X, double y0, double y1) {
  for (long r = static_cast<long>(std::floor(y0)); r < y1; ++r) {
    const double lo = std::max<double>(r, y0), hi = std::min<double>(r + 1, y1);
    if (hi - lo <= 1e-12)
      continue;
    if (blockedPixel(map, X - 1, r) && blockedPixel(map, X, r))
      return false;
  }
  for (long Y = static_cast<long>(std::floor(y0)) + 1; Y < y1; ++Y) {
    if (Y <= y0)
      continue;
    // Going down the line through (X, Y): from the stretch above to the one below. Only when a
    // free pixel above and one below are on the same side is there a way.
    const bool leftOpen = !blockedPixel(map, X - 1, Y - 1) && !blockedPixel(map, X - 1, Y);
    const bool rightOpen = !blockedPixel(map, X, Y - 1) && !blockedPixel(map, X, Y);
    if (!leftOpen && !rightOpen)
      return false;
  }
  return true;
}

// The same for the horizontal line y = Y (transposed).
bool clearAlongHorizontal(const OccupancyGrid& map, long Y, double x0, double x1) {
  for (long c = static_cast<long>(std::floor(x0)); c < x1; ++c) {
    const double lo = std::max<double>(c, x0), hi = std::min<double>(c + 1, x1);
    if (hi - lo <= 1e-12)
      continue;
    if (blockedPixel(map, c, Y - 1) && blockedPixel(map, c, Y))
      return false;
  }
  for (long X = static_cast<long>(std::floor(x0)) + 1; X < x1; ++X) {
    if (X <= x0)
      continue;
    const bool upOpen = !blockedPixel(map, X - 1, Y - 1) && !blockedPixel(map, X, Y - 1);
    const bool downOpen = !blockedPixel(map, X - 1, Y) && !blockedPixel(map, X, Y);
    if (!upOpen && !downOpen)
      return false;
  }
  return true;
}

struct Node {
  Point2 p;
  int dx = 0, dy = 0;  // a corner: the blocked pixel lies towards (dx, dy); 0, 0: an endpoint
};

// The line through a corner in direction w does not enter the corner's blocked square there.
bool tangentAt(const Node& n, Point2 w) {
  if (n.dx == 0)
    return true;
  return (w.x * n.dx) * (w.y * n.dy) <= 0.0;
}

std::vector<Node> convexCorners(const OccupancyGrid& map) {
  std::vector<Node> corners;
  for (long Y = 0; Y <= map.height(); ++Y)
    for (long X = 0; X <= map.width(); ++X) {
      const bool b00 = blockedPixel(map, X - 1, Y - 1), b10 = blockedPixel(map, X, Y - 1);
      const bool b01 = blockedPixel(map, X - 1, Y), b11 = blockedPixel(map, X, Y);
      if (b00 + b10 + b01 + b11 != 1)
        continue;
      Node n;
      n.p = {double(X), double(Y)};
      n.dx = (b00 || b01) ? -1 : 1;
      n.dy = (b00 || b10) ? -1 : 1;
      corners.push_back(n);
    }
  return corners;
}

}  // namespace

bool segmentClearOfSquares(const OccupancyGrid& map, Point2 a, Point2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  if (dx == 0.0 && dy == 0.0)
    return !blockedPixel(map, static_cast<long>(std::floor(a.x)), static_cast<long>(std::floor(a.y)));
  if (dx == 0.0 && isWhole(a.x, 0.0))
    return clearAlongVertical(map, std::lround(a.x), std::min(a.y, b.y), std::max(a.y, b.y));
  if (dy == 0.0 && isWhole(a.y, 0.0))
    return clearAlongHorizontal(map, std::lround(a.y), std::min(a.x, b.x), std::max(a.x, b.x));
  // Parameters where the segment crosses a grid line, strictly between its ends.
  std::vector<double> ts{0.0, 1.0};
  if (dx != 0.0)
    for (long X = static_cast<long>(std::floor(std::min(a.x, b.x))) + 1; X < std::max(a.x, b.x);
         ++X)
      if (X > std::min(a.x, b.x))
        ts.push_back((X - a.x) / dx);
  if (dy != 0.0)
    for (long Y = static_cast<long>(std::floor(std::min(a.y, b.y))) + 1; Y < std::max(a.y, b.y);
         ++Y)
      if (Y > std::min(a.y, b.y))
        ts.push_back((Y - a.y) / dy);
  std::sort(ts.begin(), ts.end());
  // Between two crossings the segment is inside one pixel: it must be free.
  for (std::size_t k = 1; k < ts.size(); ++k) {
    if (ts[k] - ts[k - 1] <= 1e-13)
      continue;
    const double t = 0.5 * (ts[k] + ts[k - 1]);
    if (blockedPixel(map, static_cast<long>(std::floor(a.x + dx * t)),
                     static_cast<long>(std::floor(a.y + dy * t))))
      return false;
  }
  // Through a vertex the segment goes from a pixel to the diagonally opposite one: the two pixels
  // beside that step must not both be blocked (a pinch).
  for (std::size_t k = 1; k + 1 < ts.size(); ++k) {
    const double x = a.x + dx * ts[k], y = a.y + dy * ts[k];
    if (!isWhole(x, 1e-10) || !isWhole(y, 1e-10))
      continue;
    const long X = std::lround(x), Y = std::lround(y);
    const bool sameSign = (dx > 0) == (dy > 0);
    const bool pinch = sameSign
                           ? blockedPixel(map, X, Y - 1) && blockedPixel(map, X - 1, Y)
                           : blockedPixel(map, X - 1, Y - 1) && blockedPixel(map, X, Y);
    if (pinch)
      return false;
  }
  return true;
}

std::size_t convexCornerCount(const OccupancyGrid& map) { return convexCorners(map).size(); }

std::optional<double> anyAngleOptimumLength(const OccupancyGrid& map, Point2 a, Point2 b) {
  if (blockedPixel(map, static_cast<long>(std::floor(a.x)), static_cast<long>(std::floor(a.y))) ||
      blockedPixel(map, static_cast<long>(std::floor(b.x)), static_cast<long>(std::floor(b.y))))
    return std::nullopt;
  std::vector<Node> nodes{{a, 0, 0}, {b, 0, 0}};
  for (const Node& n : convexCorners(map))
    nodes.push_back(n);
  const std::size_t goal = 1;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> g(nodes.size(), inf);
  std::vector<char> closed(nodes.size(), 0);
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  g[0] = 0.0;
  open.push({distance(a, b), 0});
  while (!open.empty()) {
    const auto [f, u] = open.top();
    open.pop();
    if (closed[u])
      continue;
    closed[u] = 1;
    if (u == goal)
      return g[goal];
    for (std::size_t v = 0; v < nodes.size(); ++v) {
      if (closed[v] || v == u)
        continue;
      const Point2 w = nodes[v].p - nodes[u].p;
      const double tentative = g[u] + w.norm();
      if (tentative >= g[v] - 1e-12)
        continue;
      if (!tangentAt(nodes[u], w) || !tangentAt(nodes[v], w))
        continue;
      if (!segmentClearOfSquares(map, nodes[u].p, nodes[v].p))
        continue;
      g[v] = tentative;
      open.push({tentative + distance(nodes[v].p, b), v});
    }
  }
  return std::nullopt;
}

}  // namespace bd::test
