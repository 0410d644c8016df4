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

}  // namespace bd::mav
