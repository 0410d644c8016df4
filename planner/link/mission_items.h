// SPDX-License-Identifier: MIT
// Waypoints in the map's metric frame <-> MISSION_ITEM_INT in MAV_FRAME_LOCAL_NED (PROTOCOL.md).
// Map frame (ROS, metres, x right, y up) -> local NED: north = map y, east = map x, down = 0
// (the MAVROS / REP 147 convention); x and y are encoded as metres * 1e4 (0.1 mm steps).
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "planner/core/geometry.h"
#include "planner/core/occupancy_grid.h"
#include "planner/link/messages.h"
#include "planner/tracking/pose.h"

namespace bd::mav {

// MISSION_ITEM_INT's x and y in a local frame are metres * 1e4 (common.xml).
inline constexpr double kLocalIntScale = 1e4;
// param2 of MAV_CMD_NAV_WAYPOINT: acceptance radius in metres; 0 lets the vehicle use its own.
inline constexpr float kDefaultAcceptanceRadius = 0.0f;
// MISSION_COUNT's count is a uint16.
inline constexpr std::size_t kMaxMissionItems = 65535;

// The map -> NED transform (a reflection across y = x: north = y, east = x); it is its own inverse.
const Eigen::Isometry2d& mapToNed();

// A planar pose in local NED: north, east (metres) and yaw (radians, from north towards east).
struct NedPose {
  double north = 0.0;
  double east = 0.0;
  double yaw = 0.0;
};

Eigen::Vector2d nedFromMap(Point2 world);  // (north, east)
Point2 mapFromNed(const Eigen::Vector2d& northEast);
// Heading: yaw_ned = pi/2 - theta_map, wrapped into (-pi, pi]; and back.
double nedYawFromMapTheta(double theta);
double mapThetaFromNedYaw(double yaw);
NedPose nedFromMap(const Pose2& pose);
Pose2 mapFromNed(const NedPose& pose);

// One NAV_WAYPOINT per point, seq 0..n-1, current = 1 on seq 0, autocontinue 1, hold 0, the given
// acceptance radius, z = 0. Throws InputError for a coordinate that is not finite or does not fit
// the int32 encoding, or for more than kMaxMissionItems points.
std::vector<MissionItemInt> missionFromWorldPath(const std::vector<Point2>& worldPath,
                                                 std::uint8_t targetSystem,
                                                 std::uint8_t targetComponent,
                                                 float acceptanceRadius = kDefaultAcceptanceRadius);
// The same for a path in the map's pixel frame (OccupancyGrid::toWorld: origin, yaw, y-down axis).
std::vector<MissionItemInt> missionFromPixelPath(const OccupancyGrid& map, const Path& pixelPath,
                                                 std::uint8_t targetSystem,
                                                 std::uint8_t targetComponent,
                                                 float acceptanceRadius = kDefaultAcceptanceRadius);

// Back to the map frame (metres); the item is assumed LOCAL_NED.
Point2 worldPointOf(const MissionItemInt& item);
std::vector<Point2> worldPathOf(const std::vector<MissionItemInt>& items);

}  // namespace bd::mav
