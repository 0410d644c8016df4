// SPDX-License-Identifier: MIT
// What every baseline planner shares: the robot-radius parameter, start/goal checks on the
// inflated map, and a stopwatch for per-phase timings.
#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planner/core/occupancy_grid.h"
#include "planner/core/parameters.h"
#include "planner/core/planner.h"
#include "planner/paths/problem_checks.h"

namespace bd::baselines {

// The "robot-radius" parameter (metres) every baseline accepts, like the bulldozer planner.
ParameterSpec robotRadiusSpec();

// The map the planner plans on: the problem's map with obstacles grown by the robot radius
// (inflateForPlanning, as the bulldozer planner does). Cached on the map pointer and the radius,
// so repeated queries on one map reuse it.
class InflatedMapCache {
 public:
  const OccupancyGrid& get(const std::shared_ptr<const OccupancyGrid>& map, double radiusMetres);
  bool lastWasHit() const { return m_hit; }
  // The map the last get() returned.
  const OccupancyGrid& current() const { return m_inflated; }

 private:
  std::shared_ptr<const OccupancyGrid> m_source;
  double m_radius = -1.0;
  OccupancyGrid m_inflated;
  bool m_hit = false;
};

// Free components of the inflated map (problem_checks.h), cached with it.
using Components = FreeComponents;

// NoPath with a message when start and goal are in different free components.
std::optional<Result> connectionFailure(const Components& components, Point2 start, Point2 goal);

// StartInvalid / GoalInvalid with a message naming the point (problem_checks.h), or nothing.
// `original` (may be null) only improves the message.
std::optional<Result> endpointFailure(const OccupancyGrid& map, Point2 start, Point2 goal,
                                      const OccupancyGrid* original = nullptr);

// The checks every baseline starts with, in this order: the parameters are valid
// (InvalidParameters), the map is inflated by "robot-radius" (cached in `inflated`, then
// inflated.current()), start and goal are free (StartInvalid / GoalInvalid) and, when `components`
// is given, in one free component (NoPath; recomputed when the inflated map changes). Returns the
// failure, or nothing when the problem may be planned.
std::optional<Result> checkProblem(const Problem& problem, const ParameterSpecs& specs,
                                   InflatedMapCache& inflated,
                                   std::unique_ptr<Components>* components = nullptr);

// The status a planner reports when its stop condition fired.
Result stoppedResult(const StopCondition& stop, const std::string& what);

// Milliseconds since construction or the last lap().
class Stopwatch {
 public:
  Stopwatch() : m_last(std::chrono::steady_clock::now()), m_first(m_last) {}
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - m_last).count();
    m_last = now;
    return ms;
  }
  double totalMs() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - m_first)
        .count();
  }

 private:
  std::chrono::steady_clock::time_point m_last;
  std::chrono::steady_clock::time_point m_first;
};

std::string formatPoint(Point2 p);

}  // namespace bd::baselines
