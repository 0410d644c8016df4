// SPDX-License-Identifier: MIT
// The reference the robot simulator drives a mission along: from the robot's pose (turning on the
// spot to face the first waypoint) through the waypoints (map frame, metres), corners blended as
// the tracking panel's reference blends them, with a speed profile from rest to rest; and where
// along it the robot passes each waypoint.
#pragma once

#include <vector>

#include "planner/core/geometry.h"
#include "planner/core/occupancy_grid.h"
#include "planner/tracking/clearance_map.h"
#include "planner/tracking/pose.h"
#include "planner/tracking/reference_trajectory.h"
#include "planner/tracking/robot_profile.h"

namespace bd::mav {

// The map the corners keep their clearance on (built once: the clearance costs a pass over it).
struct ReferenceMap {
  explicit ReferenceMap(OccupancyGrid map) : grid(std::move(map)), clearance(grid) {}
  OccupancyGrid grid;
  ClearanceMap clearance;
};

// Without a map, the smoothing's pixel defaults at the usual 0.05 m per pixel: points within
// kSimplifyWithoutMap (m) of a straighter polyline are dropped (a densely sampled curve would
// otherwise blend into crawling wiggles), and a blend shorter than kMinBlendWithoutMap (m)
// becomes a turn on the spot.
inline constexpr double kSimplifyWithoutMap = 0.025;
inline constexpr double kMinBlendWithoutMap = 0.025;

// Leading waypoints this close (m) to the robot are where it stands (a path planned from the
// robot's start, off by its 0.1 mm encoding or a hand-typed pose): a segment to them would only
// make the robot turn on the spot twice.
inline constexpr double kStartMerge = 0.02;

struct MissionReference {
  ReferenceTrajectory trajectory;  // empty when the robot already stands on every waypoint
  // Per waypoint: the arc length (m) and point of the reference's closest approach to it (on a
  // blended corner the middle of the blend, not the corner itself).
  std::vector<double> passArcLength;
  std::vector<Point2> passPoint;
  std::vector<double> passHeading;  // rad, the reference's heading there
};

// Without `map` the polyline is simplified (kSimplifyWithoutMap) and every corner blended as far
// as its two segments allow (segmentLimitedBlend);
// with it the path is smoothed as trackPath smooths a planner's path (simplified, blends that keep
// the clearance, options.clearanceFromFootprint). Throws InputError for an empty waypoint list, a
// waypoint outside the map, or bad trajectory options.
MissionReference buildMissionReference(const Pose2& start, const std::vector<Point2>& waypoints,
                                       const RobotProfile& profile,
                                       const TrajectoryOptions& options,
                                       const ReferenceMap* map = nullptr);

}  // namespace bd::mav
