// SPDX-License-Identifier: MIT
// When the robot has reached a mission waypoint. Waypoint k counts as reached, in order, once the
// reference has passed its arc length (MissionReference::passArcLength) and then either the robot
// is within its tolerance of the reference's pass point or the robot's distance to that point
// starts to grow again (its closest approach, for a robot that tracks worse than the tolerance).
// While the robot brakes off the reference (a pause), a waypoint also counts once the robot is
// past its pass point (ahead of it along the reference's heading there, within the distance
// braked): continuing then goes on to the next one instead of turning back.
#pragma once

#include <cstddef>
#include <limits>
#include <vector>

#include "planner/link/mission_reference.h"
#include "planner/tracking/pose.h"

namespace bd::mav {

class WaypointProgress {
 public:
  WaypointProgress() = default;
  // `reference` covers the waypoints `first`, `first` + 1, ... of the mission; `tolerance` (m)
  // holds one acceptance radius per waypoint of the reference.
  WaypointProgress(const MissionReference& reference, std::size_t first,
                   std::vector<double> tolerance);

  // The mission indices reached at this step (in order; several when waypoints coincide).
  std::vector<std::size_t> update(double referenceArcLength, const Pose2& robot);
  // While braking: `braked` is the distance (m) travelled since the braking began.
  std::vector<std::size_t> updateWhileBraking(const Pose2& robot, double braked);

  // The mission index of the waypoint being driven to (== first + count when all are reached).
  std::size_t next() const { return m_first + m_reached; }
  bool done() const { return m_reached == m_passArcLength.size(); }

 private:
  std::vector<double> m_passArcLength;
  std::vector<Point2> m_passPoint;
  std::vector<double> m_passHeading;
  std::size_t m_first = 0;
  std::size_t m_reached = 0;
  std::vector<double> m_tolerance;
  double m_lastDistance = std::numeric_limits<double>::infinity();

  void markReached(std::vector<std::size_t>& reached);
};

}  // namespace bd::mav
