// SPDX-License-Identifier: MIT
#include "planner/link/mission_actions.h"

namespace bd::mav {
namespace {

CommandLong command(std::uint16_t id, float param1 = 0, float param2 = 0) {
  CommandLong c;
  c.command = id;
  c.param1 = param1;
  c.param2 = param2;
  return c;
}

CommandLong arm() {
  return command(MAV_CMD_COMPONENT_ARM_DISARM, 1);
}
CommandLong disarm() {
  return command(MAV_CMD_COMPONENT_ARM_DISARM, 0);
}

std::string modeWord(Autopilot autopilot, ModeKind mode) {
  const std::optional<std::uint32_t> custom = customModeFor(autopilot, mode);
  if (!custom)
    return mode == ModeKind::Auto ? "driving" : "holding";
  Heartbeat h;
  h.autopilot = heartbeatAutopilotOf(autopilot);
  h.customMode = *custom;
  return vehicleStatusOf(h).modeName;
}

ActionPlan expect(ActionPlan plan, Autopilot autopilot, std::optional<bool> armed,
                  std::optional<ModeKind> mode) {
  plan.armed = armed;
  plan.mode = mode;
  std::string text;
  if (armed)
    text = *armed ? "armed" : "disarmed";
  // "armed in AUTO" where the autopilot names its modes, "armed and driving" where it does not.
  if (mode)
    text += (text.empty() ? ""
             : customModeFor(autopilot, *mode) ? " in "
                                                : " and ") +
            modeWord(autopilot, *mode);
  plan.expected = text;
  return plan;
}

ActionPlan planForAutopilot(Autopilot a, Action action, int resumeIndex) {
  const CommandLong toAuto = *setModeCommand(a, ModeKind::Auto);
  const CommandLong toHold = *setModeCommand(a, ModeKind::Hold);
  ActionPlan p;
  switch (action) {
    case Action::Start:
      if (a == Autopilot::ArduPilot)  // item 1: the first after home (AP_Mission::set_current_cmd)
        p.commands = {command(MAV_CMD_DO_SET_MISSION_CURRENT, 1), toAuto, arm()};
      else
        p.commands = {command(MAV_CMD_MISSION_START, 0)};  // PX4: switches to MISSION and arms
      return expect(p, a, true, ModeKind::Auto);
    case Action::Resume:
      // ArduPilot resets its mission on a disarm outside AUTO (AP_Arming_Rover::disarm) and AUTO
      // restarts it unless MIS_RESTART is 0: the current item is set first, explicitly (item
      // k + 1: home is 0), so the robot drives on from where it stopped whatever the vehicle kept.
      if (a == Autopilot::ArduPilot)
        p.commands = {command(MAV_CMD_DO_SET_MISSION_CURRENT, static_cast<float>(resumeIndex + 1)),
                      toAuto, arm()};
      else
        p.commands = {command(MAV_CMD_MISSION_START, -1)};  // -1: the current item
      return expect(p, a, true, ModeKind::Auto);
    case Action::Pause:
      p.commands = {toHold};
      return expect(p, a, std::nullopt, ModeKind::Hold);
    case Action::Continue:
      if (a == Autopilot::ArduPilot)  // as for resume: HOLD -> AUTO restarts with MIS_RESTART 1
        p.commands = {command(MAV_CMD_DO_SET_MISSION_CURRENT, static_cast<float>(resumeIndex + 1)),
                      toAuto};
      else
        p.commands = {toAuto};
      return expect(p, a, true, ModeKind::Auto);
    case Action::Stop:
      p.commands = {toHold, disarm()};
      return expect(p, a, false, ModeKind::Hold);
    case Action::EmergencyStop:
    case Action::Upload:
      break;
  }
  return p;
}

ActionPlan planForGeneric(Action action, int resumeIndex) {
  const Autopilot g = Autopilot::Generic;
  ActionPlan p;
  switch (action) {
    case Action::Start:
      p.commands = {command(MAV_CMD_MISSION_START, 0)};
      return expect(p, g, true, ModeKind::Auto);
    case Action::Resume:
      p.commands = {command(MAV_CMD_MISSION_START, static_cast<float>(resumeIndex))};
      return expect(p, g, true, ModeKind::Auto);
    case Action::Pause:
      p.commands = {command(MAV_CMD_DO_PAUSE_CONTINUE, 0)};
      return expect(p, g, std::nullopt, ModeKind::Hold);
    case Action::Continue:
      p.commands = {command(MAV_CMD_DO_PAUSE_CONTINUE, 1)};
      return expect(p, g, true, ModeKind::Auto);
    case Action::Stop:
      p.commands = {disarm()};
      return expect(p, g, false, std::nullopt);
    case Action::EmergencyStop:
    case Action::Upload:
      break;
  }
  return p;
}

}  // namespace

const char* actionName(Action action) {
  switch (action) {
    case Action::Upload: return "upload";
    case Action::Start: return "start";
    case Action::Resume: return "resume";
    case Action::Pause: return "pause";
    case Action::Continue: return "continue";
    case Action::Stop: return "stop";
    case Action::EmergencyStop: return "emergency stop";
  }
  return "?";
}

ActionPlan planAction(Autopilot autopilot, Action action, int resumeIndex) {
  if (action == Action::EmergencyStop) {
    ActionPlan p;
    p.commands = {command(MAV_CMD_COMPONENT_ARM_DISARM, 0, kForceDisarmMagic)};
    return expect(p, autopilot, false, std::nullopt);
  }
  return autopilot == Autopilot::Generic ? planForGeneric(action, resumeIndex)
                                         : planForAutopilot(autopilot, action, resumeIndex);
}

bool reached(const ActionPlan& plan, const VehicleStatus& status) {
  return (!plan.armed || *plan.armed == status.armed) && (!plan.mode || *plan.mode == status.mode);
}

}  // namespace bd::mav
