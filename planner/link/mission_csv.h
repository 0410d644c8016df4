// SPDX-License-Identifier: MIT
// The mission file the robot simulator writes after every accepted upload (--mission-out): a
// header `seq,x,y`, then one waypoint per line in metres in the map frame (the vehicle's seq; a
// global mission converted through the datum, ArduPilot's home item left out).
#pragma once

#include <string>
#include <vector>

#include "planner/link/messages.h"
#include "planner/link/mission_items.h"

namespace bd::mav {

// Numbers in their shortest form that reads back as the same double (std::to_chars), so a
// waypoint's 0.1 mm encoding shows as it is ("1.2345", not "1.2344999999999999").
std::string formatMissionCsv(const std::vector<MissionItemInt>& mission,
                             const MissionEncoding& encoding = {});

}  // namespace bd::mav
