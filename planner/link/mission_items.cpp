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

// Degrees -> degE7 (rounded to the nearest step, about 1.1 cm of latitude).
std::int32_t encodeDegrees(double degrees) {
  return static_cast<std::int32_t>(std::lround(degrees * kDegE7));
}

MissionItemInt globalWaypoint(Point2 world, const LocalTangentPlane& plane) {
  const GeoPoint g = plane.toGeodetic(world);
  MissionItemInt item;
  item.frame = MAV_FRAME_GLOBAL_RELATIVE_ALT_INT;
  item.command = MAV_CMD_NAV_WAYPOINT;
  item.x = encodeDegrees(g.latitude);
  item.y = encodeDegrees(g.longitude);
  item.z = 0.0f;  // m above home: a ground robot
  return item;
}

void checkCount(std::size_t items, std::size_t points) {
  if (items > kMaxMissionItems) {
    throw InputError("a mission holds at most " + std::to_string(kMaxMissionItems) +
                     " items; the path has " + std::to_string(points) + " points");
  }
}

}  // namespace

const char* missionFrameName(MissionFrame frame) {
  return frame == MissionFrame::Global ? "global" : "local";
}

bool isGlobalFrame(std::uint8_t frame) {
  switch (frame) {
    case MAV_FRAME_GLOBAL:
    case MAV_FRAME_GLOBAL_RELATIVE_ALT:
    case MAV_FRAME_GLOBAL_INT:
    case MAV_FRAME_GLOBAL_RELATIVE_ALT_INT:
    case MAV_FRAME_GLOBAL_TERRAIN_ALT:
    case MAV_FRAME_GLOBAL_TERRAIN_ALT_INT:
      return true;
    default:
      return false;
  }
}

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

std::vector<MissionItemInt> encodeMission(const std::vector<Point2>& worldPath,
                                          const MissionEncoding& encoding) {
  const std::size_t offset = encoding.homeItem ? 1 : 0;
  checkCount(worldPath.size() + offset, worldPath.size());
  std::optional<LocalTangentPlane> plane;
  if (encoding.frame == MissionFrame::Global) {
    if (!encoding.datum)
      throw InputError(
          "a global mission needs the map's geodetic datum (set it in the map, or give --datum "
          "LAT,LON[,HEADING])");
    plane.emplace(*encoding.datum);
  }
  std::vector<MissionItemInt> items;
  items.reserve(worldPath.size() + offset);
  const auto add = [&](Point2 world, std::size_t index) {
    MissionItemInt item = plane ? globalWaypoint(world, *plane)
                                : waypoint(world, index, encoding.targetSystem,
                                           encoding.targetComponent, encoding.acceptanceRadius);
    item.targetSystem = encoding.targetSystem;
    item.targetComponent = encoding.targetComponent;
    item.seq = static_cast<std::uint16_t>(items.size());
    item.current = items.empty() ? 1 : 0;
    item.autocontinue = 1;
    item.param2 = encoding.acceptanceRadius;
    item.missionType = MAV_MISSION_TYPE_MISSION;
    items.push_back(item);
  };
  if (encoding.homeItem && !worldPath.empty())
    add(worldPath.front(), 0);
  for (std::size_t i = 0; i < worldPath.size(); ++i)
    add(worldPath[i], i);
  return items;
}

Point2 worldPointOf(const MissionItemInt& item, const std::optional<GeoDatum>& datum) {
  if (!isGlobalFrame(item.frame))
    return worldPointOf(item);
  if (!datum)
    throw InputError("mission item " + std::to_string(item.seq) +
                     " is global (latitude / longitude) and the map has no geodetic datum");
  return LocalTangentPlane(*datum).toMap(GeoPoint{item.x / kDegE7, item.y / kDegE7});
}

std::vector<Point2> decodeMissionPath(const std::vector<MissionItemInt>& items,
                                      const MissionEncoding& encoding) {
  std::vector<Point2> path;
  for (const MissionItemInt& item : items)
    if (pathIndexOfSeq(item.seq, encoding) >= 0)
      path.push_back(worldPointOf(item, encoding.datum));
  return path;
}

int pathIndexOfSeq(int seq, const MissionEncoding& encoding) {
  return encoding.homeItem ? seq - 1 : seq;
}

int seqOfPathIndex(int index, const MissionEncoding& encoding) {
  return encoding.homeItem ? index + 1 : index;
}

std::string firstDifference(const std::vector<MissionItemInt>& sent,
                            const std::vector<MissionItemInt>& held,
                            const MissionEncoding& encoding) {
  if (sent.size() != held.size())
    return "the vehicle holds " + std::to_string(held.size()) + " items, " +
           std::to_string(sent.size()) + " were sent";
  for (std::size_t i = encoding.homeItem ? 1 : 0; i < sent.size(); ++i) {
    const MissionItemInt& a = sent[i];
    const MissionItemInt& b = held[i];
    const std::string at = "item " + std::to_string(i) + ": ";
    if (a.command != b.command)
      return at + "command " + std::to_string(a.command) + " != " + std::to_string(b.command);
    if (a.frame != b.frame && !(isGlobalFrame(a.frame) && isGlobalFrame(b.frame)))
      return at + "frame " + std::to_string(a.frame) + " != " + std::to_string(b.frame);
    if (a.x != b.x)
      return at + "x " + std::to_string(a.x) + " != " + std::to_string(b.x);
    if (a.y != b.y)
      return at + "y " + std::to_string(a.y) + " != " + std::to_string(b.y);
  }
  return {};
}

std::vector<Point2> worldPathOf(const std::vector<MissionItemInt>& items) {
  std::vector<Point2> path;
  path.reserve(items.size());
  for (const MissionItemInt& item : items)
    path.push_back(worldPointOf(item));
  return path;
}

}  // namespace bd::mav
