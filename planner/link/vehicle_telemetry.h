// SPDX-License-Identifier: MIT
// The simulated robot's pose as MAVLink telemetry, from a map-frame pose and the unicycle's
// speeds: ODOMETRY (pose in LOCAL_NED, velocities in the body frame FRD) and LOCAL_POSITION_NED
// for the generic vehicle; GLOBAL_POSITION_INT and ATTITUDE, through the map's geodetic datum,
// as ArduPilot and PX4 stream them (PROTOCOL.md, "Telemetry"). And the station's way back.
#pragma once

#include <cstdint>

#include "planner/core/geo_datum.h"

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

// lat / lon degE7 of the pose (the local tangent plane of the datum), alt and relative_alt 0 (a
// ground robot at home's height), velocity north / east in cm/s, hdg the compass bearing in cdeg.
GlobalPositionInt globalPositionOf(const Pose2& pose, const VelocityCommand& velocity,
                                   const LocalTangentPlane& plane, std::uint32_t timeBootMs);
// yaw the compass bearing in (-pi, pi], yawspeed = -w (clockwise about down); roll, pitch 0.
Attitude attitudeOf(const Pose2& pose, const VelocityCommand& velocity,
                    const LocalTangentPlane& plane, std::uint32_t timeBootMs);

// The station's side: GLOBAL_POSITION_INT's position in the map frame; ATTITUDE's yaw as a map
// heading.
Point2 mapPointOf(const GlobalPositionInt& position, const LocalTangentPlane& plane);
double mapThetaOf(const Attitude& attitude, const LocalTangentPlane& plane);

}  // namespace bd::mav
