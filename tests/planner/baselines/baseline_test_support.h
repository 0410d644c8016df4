// SPDX-License-Identifier: MIT
// Small maps the baseline tests make, and checks that do not trust the planner under test.
#pragma once

#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "planner/core/geometry.h"
#include "planner/core/occupancy_grid.h"
#include "planner/optimizers/random.h"
#include "tests/support/path_checks.h"

namespace bd::test {

inline std::shared_ptr<OccupancyGrid> emptyMap(int w, int h) {
  return std::make_shared<OccupancyGrid>(w, h, 0.05);
}

inline void fillRect(OccupancyGrid& map, int x0, int y0, int x1, int y1) {
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      if (map.inBounds(x, y))
        map.setState(x, y, CellState::Occupied);
}

// Random obstacles at `density`, with the border free. The product's own generator (not a
// std::*_distribution, whose numbers differ between standard libraries): the same map everywhere.
inline std::shared_ptr<OccupancyGrid> randomMap(int w, int h, double density, unsigned seed) {
  auto map = emptyMap(w, h);
  Random rng(seed);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (rng.uniform() < density)
        map->setState(x, y, CellState::Occupied);
  return map;
}

// A U opening to the left (away from the goal on the right): walls 3 px thick.
//   the U spans x in [40, 70), y in [30, 70) on a 120x100 map; start inside at (55, 50),
//   goal at (105, 50) behind the U's bottom.
inline std::shared_ptr<OccupancyGrid> uTrapMap() {
  auto map = emptyMap(120, 100);
  fillRect(*map, 40, 30, 70, 33);  // top arm
  fillRect(*map, 40, 67, 70, 70);  // bottom arm
  fillRect(*map, 67, 30, 70, 70);  // closed side, facing the goal
  return map;
}
inline Point2 uTrapStart() {
  return {50.5, 50.5};
}
inline Point2 uTrapGoal() {
  return {105.5, 50.5};
}

// The path is collision-free by the planner tests' exact segment check (tests/support/path_checks):
// every pixel a segment crosses is free, and a segment through the vertex where two blocked pixels
// touch diagonally collides. Sampling points alone would miss that squeeze between the corners.
inline bool collisionFree(const OccupancyGrid& map, const Path& path) {
  const std::optional<std::string> collision = findCollision(map, path);
  if (collision)
    std::fprintf(stderr, "collision: %s\n", collision->c_str());
  return !collision.has_value();
}

// 8-connected shortest path cost between two cells (sqrt 2 diagonals, no corner cutting), by a
// plain O(N^2) Dijkstra with no heap and no heuristic; infinity when unreachable.
inline double bruteForceOctile(const OccupancyGrid& map, Cell s, Cell g) {
  const int w = map.width(), h = map.height();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(static_cast<std::size_t>(w) * h, inf);
  std::vector<char> done(dist.size(), 0);
  dist[s.row * w + s.col] = 0;
  for (;;) {
    int best = -1;
    for (int i = 0; i < w * h; ++i)
      if (!done[i] && dist[i] < inf && (best < 0 || dist[i] < dist[best]))
        best = i;
    if (best < 0)
      return inf;
    if (best == g.row * w + g.col)
      return dist[best];
    done[best] = 1;
    const int c = best % w, r = best / w;
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        if (!dc && !dr)
          continue;
        if (!map.isFree(c + dc, r + dr))
          continue;
        if (dc && dr && (!map.isFree(c + dc, r) || !map.isFree(c, r + dr)))
          continue;
        const double d = dist[best] + ((dc && dr) ? std::sqrt(2.0) : 1.0);
        double& n = dist[(r + dr) * w + c + dc];
        if (d < n)
          n = d;
      }
  }
}

}  // namespace bd::test
