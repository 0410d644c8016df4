// SPDX-License-Identifier: MIT
#include "planner/link/vehicle_telemetry.h"

#include <cmath>

#include "planner/link/mission_items.h"

namespace bd::mav {

Odometry odometryOf(const Pose2& pose, const VelocityCommand& velocity, std::uint64_t timeUsec) {
  const NedPose ned = nedFromMap(pose);
  Odometry o;
  o.timeUsec = timeUsec;
  o.frameId = MAV_FRAME_LOCAL_NED;
  o.childFrameId = kMavFrameBodyFrd;
  o.x = static_cast<float>(ned.north);
  o.y = static_cast<float>(ned.east);
  o.z = 0.0f;
  o.q = {static_cast<float>(std::cos(ned.yaw / 2)), 0.0f, 0.0f,
         static_cast<float>(std::sin(ned.yaw / 2))};
  o.vx = static_cast<float>(velocity.v);
  o.yawspeed = static_cast<float>(-velocity.w);
  o.estimatorType = kMavEstimatorTypeNaive;
  o.quality = 100;
  return o;
}

LocalPositionNed localPositionOf(const Pose2& pose, const VelocityCommand& velocity,
                                 std::uint32_t timeBootMs) {
  const NedPose ned = nedFromMap(pose);
  const Eigen::Vector2d v =
      nedFromMap(Point2{velocity.v * std::cos(pose.theta), velocity.v * std::sin(pose.theta)});
  LocalPositionNed p;
  p.timeBootMs = timeBootMs;
  p.x = static_cast<float>(ned.north);
  p.y = static_cast<float>(ned.east);
  p.vx = static_cast<float>(v.x());
  p.vy = static_cast<float>(v.y());
  return p;
}

GlobalPositionInt globalPositionOf(const Pose2& pose, const VelocityCommand& velocity,
                                   const LocalTangentPlane& plane, std::uint32_t timeBootMs) {
  const GeoPoint g = plane.toGeodetic(Point2{pose.x, pose.y});
  const double bearing = plane.bearingFromMapTheta(pose.theta);  // from north towards east
  GlobalPositionInt m;
  m.timeBootMs = timeBootMs;
  m.lat = static_cast<std::int32_t>(std::lround(g.latitude * 1e7));
  m.lon = static_cast<std::int32_t>(std::lround(g.longitude * 1e7));
  m.vx = static_cast<std::int16_t>(std::lround(velocity.v * std::cos(bearing) * 100.0));
  m.vy = static_cast<std::int16_t>(std::lround(velocity.v * std::sin(bearing) * 100.0));
  double cdeg = std::fmod(bearing * 18000.0 / M_PI, 36000.0);
  if (cdeg < 0)
    cdeg += 36000.0;
  m.hdg = static_cast<std::uint16_t>(std::lround(cdeg) % 36000);
  return m;
}

Attitude attitudeOf(const Pose2& pose, const VelocityCommand& velocity,
                    const LocalTangentPlane& plane, std::uint32_t timeBootMs) {
  Attitude a;
  a.timeBootMs = timeBootMs;
  a.yaw = static_cast<float>(wrapAngle(plane.bearingFromMapTheta(pose.theta)));
  a.yawspeed = static_cast<float>(-velocity.w);
  return a;
}

Point2 mapPointOf(const GlobalPositionInt& position, const LocalTangentPlane& plane) {
  return plane.toMap(GeoPoint{position.lat / 1e7, position.lon / 1e7});
}

double mapThetaOf(const Attitude& attitude, const LocalTangentPlane& plane) {
  return wrapAngle(plane.mapThetaFromBearing(attitude.yaw));
}

}  // namespace bd::mav
