// SPDX-License-Identifier: MIT
// The simulated robot's pose as MAVLink telemetry: ODOMETRY (pose in LOCAL_NED, velocities in the
// body frame FRD) and LOCAL_POSITION_NED, from a map-frame pose and the unicycle's speeds.
#pragma once

#include <cstdint>

#include "planner/link/messages.h"
#include "planner/tracking/kanayama_controller.h"
#include "planner/tracking/pose.h"

namespace bd::mav {

// common.xml MAV_FRAME_BODY_FRD: x forward, y right, z down (ODOMETRY's child frame).
inline constexpr std::uint8_t kMavFrameBodyFrd = 12;
// common.xml MAV_ESTIMATOR_TYPE_NAIVE: no real covariance behind the estimate (a simulator's
// truth).
inline constexpr std::uint8_t kMavEstimatorTypeNaive = 1;

// Position north = map y, east = map x, down 0; q the rotation body FRD -> NED (yaw only, yaw_ned =
// pi/2 - theta); vx the forward speed, yawspeed = -w (the map turns counter-clockwise about up,
// FRD's yaw is clockwise about down). The covariances are zero: the simulator knows its pose.
Odometry odometryOf(const Pose2& pose, const VelocityCommand& velocity, std::uint64_t timeUsec);

// Position as above, velocity in NED (north, east, down).
LocalPositionNed localPositionOf(const Pose2& pose, const VelocityCommand& velocity,
                                 std::uint32_t timeBootMs);

}  // namespace bd::mav
