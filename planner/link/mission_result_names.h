// SPDX-License-Identifier: MIT
// Names of the MAVLink result enums, for messages a user reads ("MAV_MISSION_NO_SPACE (4)").
#pragma once

#include <cstdint>
#include <string>

namespace bd::mav {

// "MAV_MISSION_NO_SPACE (4)"; an unknown value gives "MAV_MISSION_RESULT 99".
std::string missionResultName(std::uint8_t result);
// "MAV_RESULT_DENIED (2)".
std::string commandResultName(std::uint8_t result);
// "MAV_CMD_MISSION_START (300)" for the commands the link sends, else "MAV_CMD 123".
std::string commandName(std::uint16_t command);

}  // namespace bd::mav
