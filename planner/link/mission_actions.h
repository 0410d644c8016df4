// SPDX-License-Identifier: MIT
// What the station sends for each thing a user asks of the robot, per autopilot, and what the
// vehicle's HEARTBEAT must then show for it to have happened (PROTOCOL.md, "Starting, pausing,
// stopping"). Success is the vehicle's own state, not a COMMAND_ACK.
//
// | action   | ArduPilot Rover                          | PX4                         | generic              |
// |----------|------------------------------------------|-----------------------------|----------------------|
// | start    | DO_SET_MISSION_CURRENT 1, DO_SET_MODE    | MISSION_START 0 (arms)      | MISSION_START 0      |
// |          | AUTO (10), ARM                           |                             |                      |
// | resume   | DO_SET_MISSION_CURRENT k+1, DO_SET_MODE  | MISSION_START -1 (current)  | MISSION_START k      |
// |          | AUTO, ARM                                |                             |                      |
// | pause    | DO_SET_MODE HOLD (4)                     | DO_SET_MODE AUTO LOITER     | DO_PAUSE_CONTINUE 0  |
// | continue | DO_SET_MISSION_CURRENT k+1, DO_SET_MODE  | DO_SET_MODE AUTO MISSION    | DO_PAUSE_CONTINUE 1  |
// |          | AUTO                                     |                             |                      |
// | stop     | DO_SET_MODE HOLD, DISARM                 | DO_SET_MODE LOITER, DISARM  | DISARM               |
// | e-stop   | DISARM forced (param2 21196) on all three                                              |
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "planner/link/autopilot.h"
#include "planner/link/messages.h"

namespace bd::mav {

enum class Action { Upload, Start, Resume, Pause, Continue, Stop, EmergencyStop };
const char* actionName(Action action);  // "upload", "start", ...

struct ActionPlan {
  std::vector<CommandLong> commands;  // sent one after the other, each once ACKed
  // What the HEARTBEAT must show afterwards (unset: anything).
  std::optional<bool> armed;
  std::optional<ModeKind> mode;
  std::string expected;  // "armed in AUTO", for a message when it does not come
};

// resumeIndex: the path index k to resume or continue from (the generic vehicle's MISSION_START
// param1; ArduPilot's DO_SET_MISSION_CURRENT k + 1, past its home item).
ActionPlan planAction(Autopilot autopilot, Action action, int resumeIndex = 0);

// True when the vehicle's status shows what the plan expects.
bool reached(const ActionPlan& plan, const VehicleStatus& status);

}  // namespace bd::mav
