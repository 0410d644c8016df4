// SPDX-License-Identifier: MIT
#include "planner/link/mission_result_names.h"

#include <array>

#include "planner/link/messages.h"

namespace bd::mav {

std::string missionResultName(std::uint8_t result) {
  static constexpr std::array<const char*, 16> kNames = {"MAV_MISSION_ACCEPTED",
                                                         "MAV_MISSION_ERROR",
                                                         "MAV_MISSION_UNSUPPORTED_FRAME",
                                                         "MAV_MISSION_UNSUPPORTED",
                                                         "MAV_MISSION_NO_SPACE",
                                                         "MAV_MISSION_INVALID",
                                                         "MAV_MISSION_INVALID_PARAM1",
                                                         "MAV_MISSION_INVALID_PARAM2",
                                                         "MAV_MISSION_INVALID_PARAM3",
                                                         "MAV_MISSION_INVALID_PARAM4",
                                                         "MAV_MISSION_INVALID_PARAM5_X",
                                                         "MAV_MISSION_INVALID_PARAM6_Y",
                                                         "MAV_MISSION_INVALID_PARAM7",
                                                         "MAV_MISSION_INVALID_SEQUENCE",
                                                         "MAV_MISSION_DENIED",
                                                         "MAV_MISSION_OPERATION_CANCELLED"};
  if (result >= kNames.size())
    return "MAV_MISSION_RESULT " + std::to_string(result);
  return std::string(kNames[result]) + " (" + std::to_string(result) + ")";
}

std::string commandResultName(std::uint8_t result) {
  static constexpr std::array<const char*, 7> kNames = {
      "MAV_RESULT_ACCEPTED", "MAV_RESULT_TEMPORARILY_REJECTED",
      "MAV_RESULT_DENIED",   "MAV_RESULT_UNSUPPORTED",
      "MAV_RESULT_FAILED",   "MAV_RESULT_IN_PROGRESS",
      "MAV_RESULT_CANCELLED"};
  if (result >= kNames.size())
    return "MAV_RESULT " + std::to_string(result);
  return std::string(kNames[result]) + " (" + std::to_string(result) + ")";
}

std::string commandName(std::uint16_t command) {
  const char* name = nullptr;
  switch (command) {
    case MAV_CMD_NAV_WAYPOINT:
      name = "MAV_CMD_NAV_WAYPOINT";
      break;
    case MAV_CMD_DO_PAUSE_CONTINUE:
      name = "MAV_CMD_DO_PAUSE_CONTINUE";
      break;
    case MAV_CMD_DO_SET_MISSION_CURRENT:
      name = "MAV_CMD_DO_SET_MISSION_CURRENT";
      break;
    case MAV_CMD_MISSION_START:
      name = "MAV_CMD_MISSION_START";
      break;
    case MAV_CMD_COMPONENT_ARM_DISARM:
      name = "MAV_CMD_COMPONENT_ARM_DISARM";
      break;
    default:
      return "MAV_CMD " + std::to_string(command);
  }
  return std::string(name) + " (" + std::to_string(command) + ")";
}

}  // namespace bd::mav
