// SPDX-License-Identifier: MIT
// One readable line per MAVLink message for the link's log ("MISSION_COUNT count=12",
// "MISSION_ACK MAV_MISSION_ACCEPTED (0)"), and which messages are periodic telemetry.
#pragma once

#include <QString>

#include "planner/link/messages.h"

namespace bd {

// The message's name and its telling fields.
QString describeMessage(const mav::Message& message);

// HEARTBEAT, ODOMETRY, LOCAL_POSITION_NED and MISSION_CURRENT arrive several times a second: the
// log summarises them instead of listing each.
bool isPeriodicTelemetry(const mav::Message& message);

}  // namespace bd
