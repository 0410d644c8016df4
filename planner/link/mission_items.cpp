// SPDX-License-Identifier: MIT
#include "planner/link/mission_items.h"

#include <cmath>
#include <limits>
#include <string>

#include "planner/core/input_error.h"

namespace bd::mav {
namespace {

// Metres -> the int32 of MISSION_ITEM_INT (rounded to the nearest 0.1 mm).
std::int32_t encodeMetres(double metres, std::size_t index, const char* axis) {
  const double scaled = std::round(metres * kLocalIntScale);
  if (!std::isfinite(scaled) || scaled < std::numeric_limits<std::int32_t>::min() ||
      scaled > std::numeric_limits<std::int32_t>::max()) {
    throw InputError("waypoint " + std::to_string(index) + ": " + axis + " = " +
                     std::to_string(metres) +
                     " m does not fit MISSION_ITEM_INT (|value| <= 214748.3647 m, finite)");
  }
  return static_cast<std::int32_t>(scaled);
}

MissionItemInt waypoint(Point2 world, std::size_t index, std::uint8_t targetSystem,
                        std::uint8_t targetComponent, float acceptanceRadius) {
  const Eigen::Vector2d ne = nedFromMap(world);
  MissionItemInt item;
  item.targetSystem = targetSystem;
  item.targetComponent = targetComponent;
  item.seq = static_cast<std::uint16_t>(index);
  item.frame = MAV_FRAME_LOCAL_NED;
  item.command = MAV_CMD_NAV_WAYPOINT;
  item.current = index == 0 ? 1 : 0;
  item.autocontinue = 1;
  item.param1 = 0.0f;  // hold time, s
  item.param2 = acceptanceRadius;
  item.x = encodeMetres(ne.x(), index, "north");
  item.y = encodeMetres(ne.y(), index, "east");
  item.z = 0.0f;  // a ground robot: on the ground plane
  item.missionType = MAV_MISSION_TYPE_MISSION;
  return item;
}

}  // namespace

const Eigen::Isometry2d& mapToNed() {
  static const Eigen::Isometry2d transform = [] {
    Eigen::Isometry2d t = Eigen::Isometry2d::Identity();
    t.linear() << 0.0, 1.0,  // north = map y
        1.0, 0.0;            // east = map x
    return t;
  }();
  return transform;
}

Eigen::Vector2d nedFromMap(Point2 world) {
  return mapToNed() * Eigen::Vector2d(world.x, world.y);
}

Point2 mapFromNed(const Eigen::Vector2d& northEast) {
  const Eigen::Vector2d xy = mapToNed().inverse() * northEast;
  return {xy.x(), xy.y()};
}

double nedYawFromMapTheta(double theta) {
  return wrapAngle(M_PI / 2 - theta);
}
double mapThetaFromNedYaw(double yaw) {
  return wrapAngle(M_PI / 2 - yaw);
}

NedPose nedFromMap(const Pose2& pose) {
  const Eigen::Vector2d ne = nedFromMap(Point2{pose.x, pose.y});
  return {ne.x(), ne.y(), nedYawFromMapTheta(pose.theta)};
}

Pose2 mapFromNed(const NedPose& pose) {
  const Point2 p = mapFromNed(Eigen::Vector2d(pose.north, pose.east));
  return {p.x, p.y, mapThetaFromNedYaw(pose.yaw)};
}

std::vector<MissionItemInt> missionFromWorldPath(const std::vector<Point2>& worldPath,
                                                 std::uint8_t targetSystem,
                                                 std::uint8_t targetComponent,
                                                 float acceptanceRadius) {
  if (worldPath.size() > kMaxMissionItems) {
    throw InputError("a mission holds at most " + std::to_string(kMaxMissionItems) +
                     " waypoints; the path has " + std::to_string(worldPath.size()));
  }
  std::vector<MissionItemInt> items;
  items.reserve(worldPath.size());
  for (std::size_t i = 0; i < worldPath.size(); ++i)
    items.push_back(waypoint(worldPath[i], i, targetSystem, targetComponent, acceptanceRadius));
  return items;
}

std::vector<MissionItemInt> missionFromPixelPath(const OccupancyGrid& map, const Path& pixelPath,
                                                 std::uint8_t targetSystem,
                                                 std::uint8_t targetComponent,
                                                 float acceptanceRadius) {
  std::vector<Point2> world;
  world.reserve(pixelPath.size());
  for (const Point2& p : pixelPath)
    world.push_back(map.toWorld(p));
  return missionFromWorldPath(world, targetSystem, targetComponent, acceptanceRadius);
}

Point2 worldPointOf(const MissionItemInt& item) {
  return mapFromNed(Eigen::Vector2d(item.x / kLocalIntScale, item.y / kLocalIntScale));
}

std::vector<Point2> worldPathOf(const std::vector<MissionItemInt>& items) {
  std::vector<Point2> path;
  path.reserve(items.size());
  for (const MissionItemInt& item : items)
    path.push_back(worldPointOf(item));
  return path;
}

}  // namespace bd::mav
