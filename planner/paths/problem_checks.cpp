// SPDX-License-Identifier: MIT
#include "planner/paths/problem_checks.h"

#include <cmath>
#include <cstdio>

#include "planner/map/inflation.h"

namespace bd {

namespace {

std::string formatPoint(Point2 p) {
  char text[64];
  std::snprintf(text, sizeof text, "(%.2f, %.2f)", p.x, p.y);
  return text;
}

std::optional<CheckFailure> checkOne(const char* what, PlanStatus status,
                                     const OccupancyGrid& planningMap, Point2 p,
                                     const OccupancyGrid* originalMap) {
  const std::string name = std::string(what) + " " + formatPoint(p);
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !planningMap.contains(p)) {
    return CheckFailure{status, name + " is outside the " + std::to_string(planningMap.width()) +
                                    "x" + std::to_string(planningMap.height()) + " map"};
  }
  if (planningMap.isFree(p))
    return std::nullopt;
  if (originalMap && originalMap->isFree(p))
    return CheckFailure{status, name + " is within the robot radius of an obstacle"};
  return CheckFailure{status, name + " is in an obstacle"};
}

}  // namespace

std::optional<CheckFailure> checkEndpoints(const OccupancyGrid& planningMap, Point2 start,
                                           Point2 goal, const OccupancyGrid* originalMap) {
  if (auto f = checkOne("start", PlanStatus::StartInvalid, planningMap, start, originalMap))
    return f;
  return checkOne("goal", PlanStatus::GoalInvalid, planningMap, goal, originalMap);
}

FreeComponents::FreeComponents(const OccupancyGrid& grid)
    : m_labels(grid.width(), grid.height(), 0) {
  const int w = grid.width(), h = grid.height();
  std::vector<int> stack;
  for (int row = 0; row < h; ++row) {
    for (int col = 0; col < w; ++col) {
      if (!grid.isFree(col, row) || m_labels(col, row) != 0)
        continue;
      const int label = ++m_count;
      m_labels(col, row) = label;
      stack.assign(1, row * w + col);
      while (!stack.empty()) {
        const int i = stack.back();
        stack.pop_back();
        const int c = i % w, r = i / w;
        const int nc[4] = {c - 1, c + 1, c, c};
        const int nr[4] = {r, r, r - 1, r + 1};
        for (int k = 0; k < 4; ++k) {
          if (!grid.isFree(nc[k], nr[k]) || m_labels(nc[k], nr[k]) != 0)
            continue;
          m_labels(nc[k], nr[k]) = label;
          stack.push_back(nr[k] * w + nc[k]);
        }
      }
    }
  }
}

std::optional<CheckFailure> checkConnected(const FreeComponents& components, Point2 start,
                                           Point2 goal) {
  if (components.connected(start, goal))
    return std::nullopt;
  return CheckFailure{PlanStatus::NoPath, "start " + formatPoint(start) + " and goal " +
                                              formatPoint(goal) +
                                              " are in different free regions of the map"};
}

OccupancyGrid inflateForPlanning(const OccupancyGrid& map, double radiusMetres) {
  if (!(radiusMetres > 0.0) || map.width() == 0 || map.height() == 0)
    return map;
  return inflate(map, radiusMetres);  // planner/map: square to square, exact
}

}  // namespace bd
