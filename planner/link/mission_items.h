// SPDX-License-Identifier: MIT
// Waypoints in the map's metric frame <-> MISSION_ITEM_INT (PROTOCOL.md, "Frames"), in one of two
// encodings:
// - local: MAV_FRAME_LOCAL_NED, north = map y, east = map x, down = 0 (the MAVROS / REP 147
//   convention); x and y are metres * 1e4 (0.1 mm steps). For custom receivers (the generic
//   simulator); ArduPilot and PX4 refuse it.
// - global: MAV_FRAME_GLOBAL_RELATIVE_ALT_INT, x = latitude degE7, y = longitude degE7, z = 0 m
//   above home, through the map's geodetic datum (planner/core/geo_datum.h). ArduPilot
//   (AP_Mission::mavlink_int_to_mission_cmd) and PX4 (MavlinkMissionManager::
//   parse_mavlink_mission_item) accept it for NAV_WAYPOINT.
// ArduPilot keeps its home position at seq 0 and starts a mission at seq 1: with `homeItem` the
// mission gets a seq-0 item (the path's first point; the vehicle ignores what it holds) and every
// path point moves up by one.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "planner/core/geo_datum.h"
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

// MISSION_ITEM_INT's x and y in the global _INT frames are degrees * 1e7.
inline constexpr double kDegE7 = 1e7;

enum class MissionFrame { Local, Global };
const char* missionFrameName(MissionFrame frame);  // "local", "global"

// How a path becomes mission items for one vehicle.
struct MissionEncoding {
  MissionFrame frame = MissionFrame::Local;
  std::optional<GeoDatum> datum;  // required by the global frame
  bool homeItem = false;          // seq 0 is the vehicle's home (ArduPilot)
  float acceptanceRadius = kDefaultAcceptanceRadius;
  std::uint8_t targetSystem = 1, targetComponent = 1;
  friend bool operator==(const MissionEncoding&, const MissionEncoding&) = default;
};

// The frames ArduPilot and PX4 read as latitude / longitude (MAV_FRAME_GLOBAL*, _INT or not).
bool isGlobalFrame(std::uint8_t frame);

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

// The path as the encoding's items: the home item first when asked for, then one NAV_WAYPOINT
// per point (current = 1 on the first item). Throws InputError for a global encoding without a
// datum, a point that does not fit the int32 encoding, or more items than MISSION_COUNT holds.
std::vector<MissionItemInt> encodeMission(const std::vector<Point2>& worldPath,
                                          const MissionEncoding& encoding);
// One item's position in the map frame: local items as worldPointOf, global ones through the
// datum (InputError when the item is global and there is none).
Point2 worldPointOf(const MissionItemInt& item, const std::optional<GeoDatum>& datum);
// The path points of a mission the vehicle holds: the home item left out.
std::vector<Point2> decodeMissionPath(const std::vector<MissionItemInt>& items,
                                      const MissionEncoding& encoding);
// A vehicle's mission seq (MISSION_CURRENT, MISSION_ITEM_REACHED) as an index into the path, and
// back; -1 for the home item.
int pathIndexOfSeq(int seq, const MissionEncoding& encoding);
int seqOfPathIndex(int index, const MissionEncoding& encoding);
// Where the mission a vehicle holds differs from the one sent, for the read-back check: "" when
// every item has the same command and position (in their integer units: exact) and a frame of the
// same kind (ArduPilot reads GLOBAL_RELATIVE_ALT_INT back as GLOBAL_RELATIVE_ALT), else
// "item 7: x 481371540 != 481371541". The home item is not compared (the vehicle keeps its own).
std::string firstDifference(const std::vector<MissionItemInt>& sent,
                            const std::vector<MissionItemInt>& held,
                            const MissionEncoding& encoding);

}  // namespace bd::mav
