// SPDX-License-Identifier: MIT
#include "planner/link/waypoint_progress.h"

#include <cmath>
#include <utility>

namespace bd::mav {

WaypointProgress::WaypointProgress(const MissionReference& reference, std::size_t first,
                                   std::vector<double> tolerance)
    : m_passArcLength(reference.passArcLength),
      m_passPoint(reference.passPoint),
      m_passHeading(reference.passHeading),
      m_first(first),
      m_tolerance(std::move(tolerance)) {}

std::vector<std::size_t> WaypointProgress::update(double referenceArcLength, const Pose2& robot) {
  // Arc lengths come from the same samples, so a small slack absorbs the interpolation's rounding.
  constexpr double kSlack = 1e-9;
  std::vector<std::size_t> reached;
  while (!done() && referenceArcLength >= m_passArcLength[m_reached] - kSlack) {
    const Point2 pass = m_passPoint[m_reached];
    const double d = std::hypot(robot.x - pass.x, robot.y - pass.y);
    if (d > m_tolerance[m_reached] && d <= m_lastDistance) {  // still coming closer
      m_lastDistance = d;
      break;
    }
    markReached(reached);
  }
  return reached;
}

std::vector<std::size_t> WaypointProgress::updateWhileBraking(const Pose2& robot, double braked) {
  std::vector<std::size_t> reached;
  while (!done()) {
    const Point2 pass = m_passPoint[m_reached];
    const double dx = robot.x - pass.x, dy = robot.y - pass.y;
    const double d = std::hypot(dx, dy);
    const double h = m_passHeading[m_reached];
    const double ahead = dx * std::cos(h) + dy * std::sin(h);
    if (d > m_tolerance[m_reached] && !(ahead >= 0.0 && d <= braked + m_tolerance[m_reached]))
      break;
    markReached(reached);
  }
  return reached;
}

void WaypointProgress::markReached(std::vector<std::size_t>& reached) {
  reached.push_back(next());
  ++m_reached;
  m_lastDistance = std::numeric_limits<double>::infinity();
}

}  // namespace bd::mav
