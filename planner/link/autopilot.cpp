// SPDX-License-Identifier: MIT
#include "planner/link/autopilot.h"

#include <cmath>

namespace bd::mav {
namespace {

std::string roverModeName(std::uint32_t mode) {
  switch (static_cast<RoverMode>(mode)) {
    case RoverMode::Manual: return "MANUAL";
    case RoverMode::Acro: return "ACRO";
    case RoverMode::Steering: return "STEERING";
    case RoverMode::Hold: return "HOLD";
    case RoverMode::Loiter: return "LOITER";
    case RoverMode::Follow: return "FOLLOW";
    case RoverMode::Simple: return "SIMPLE";
    case RoverMode::Dock: return "DOCK";
    case RoverMode::Circle: return "CIRCLE";
    case RoverMode::Auto: return "AUTO";
    case RoverMode::Rtl: return "RTL";
    case RoverMode::SmartRtl: return "SMART_RTL";
    case RoverMode::Guided: return "GUIDED";
    case RoverMode::Initialising: return "INITIALISING";
  }
  return "mode " + std::to_string(mode);
}

ModeKind roverModeKind(std::uint32_t mode) {
  switch (static_cast<RoverMode>(mode)) {
    case RoverMode::Auto: return ModeKind::Auto;
    case RoverMode::Hold: return ModeKind::Hold;
    case RoverMode::Manual: return ModeKind::Manual;
    default: return ModeKind::Other;
  }
}

std::uint8_t px4Main(std::uint32_t customMode) {
  return static_cast<std::uint8_t>((customMode >> 16) & 0xFF);
}
std::uint8_t px4Sub(std::uint32_t customMode) {
  return static_cast<std::uint8_t>((customMode >> 24) & 0xFF);
}

std::string px4ModeName(std::uint32_t customMode) {
  static const char* const kMain[] = {"",     "MANUAL", "ALTCTL",   "POSCTL",
                                      "AUTO", "ACRO",   "OFFBOARD", "STABILIZED"};
  static const char* const kAuto[] = {"",        "READY", "TAKEOFF", "LOITER",
                                      "MISSION", "RTL",   "LAND"};
  const std::uint8_t main = px4Main(customMode), sub = px4Sub(customMode);
  if (main == 0 || main > 7)
    return "mode " + std::to_string(customMode);
  std::string name = kMain[main];
  if (main == static_cast<std::uint8_t>(Px4MainMode::Auto))
    name += sub >= 1 && sub <= 6 ? std::string(" ") + kAuto[sub] : " " + std::to_string(sub);
  return name;
}

ModeKind px4ModeKind(std::uint32_t customMode) {
  const auto main = static_cast<Px4MainMode>(px4Main(customMode));
  const auto sub = static_cast<Px4AutoMode>(px4Sub(customMode));
  if (main == Px4MainMode::Manual)
    return ModeKind::Manual;
  if (main != Px4MainMode::Auto)
    return ModeKind::Other;
  if (sub == Px4AutoMode::Mission)
    return ModeKind::Auto;
  if (sub == Px4AutoMode::Loiter)
    return ModeKind::Hold;
  return ModeKind::Other;
}

std::string genericModeName(std::uint32_t mode) {
  static const char* const kNames[] = {"Idle",    "Driving",          "Paused",
                                       "Holding", "EmergencyStopped", "Finished"};
  return mode < 6 ? kNames[mode] : "mode " + std::to_string(mode);
}

ModeKind genericModeKind(std::uint32_t mode) {
  switch (static_cast<GenericMode>(mode)) {
    case GenericMode::Driving: return ModeKind::Auto;
    case GenericMode::Paused:
    case GenericMode::Holding: return ModeKind::Hold;
    default: return ModeKind::Other;
  }
}

}  // namespace

const char* autopilotName(Autopilot autopilot) {
  switch (autopilot) {
    case Autopilot::ArduPilot: return "ardupilot";
    case Autopilot::Px4: return "px4";
    case Autopilot::Generic: break;
  }
  return "generic";
}

std::optional<Autopilot> parseAutopilot(const std::string& name) {
  for (Autopilot a : {Autopilot::Generic, Autopilot::ArduPilot, Autopilot::Px4})
    if (name == autopilotName(a))
      return a;
  return std::nullopt;
}

Autopilot autopilotOf(const Heartbeat& heartbeat) {
  switch (heartbeat.autopilot) {
    case MAV_AUTOPILOT_ARDUPILOTMEGA: return Autopilot::ArduPilot;
    case MAV_AUTOPILOT_PX4: return Autopilot::Px4;
    default: return Autopilot::Generic;
  }
}

std::uint8_t heartbeatAutopilotOf(Autopilot autopilot) {
  switch (autopilot) {
    case Autopilot::ArduPilot: return MAV_AUTOPILOT_ARDUPILOTMEGA;
    case Autopilot::Px4: return MAV_AUTOPILOT_PX4;
    case Autopilot::Generic: break;
  }
  return MAV_AUTOPILOT_GENERIC;
}

bool isAutopilotHeartbeat(const Heartbeat& h) {
  if (h.autopilot == MAV_AUTOPILOT_INVALID)
    return false;  // gimbals, cameras, companion computers, other ground stations
  switch (h.type) {
    case MAV_TYPE_GCS:
    case MAV_TYPE_GIMBAL:
    case MAV_TYPE_CAMERA:
    case MAV_TYPE_ONBOARD_CONTROLLER:
    case MAV_TYPE_ANTENNA_TRACKER:
      return false;
    default:
      return true;
  }
}

std::uint32_t px4CustomMode(Px4MainMode main, std::uint8_t sub) {
  return (static_cast<std::uint32_t>(main) << 16) | (static_cast<std::uint32_t>(sub) << 24);
}

VehicleStatus vehicleStatusOf(const Heartbeat& h) {
  VehicleStatus s;
  s.autopilot = autopilotOf(h);
  s.armed = (h.baseMode & MAV_MODE_FLAG_SAFETY_ARMED) != 0;
  s.systemStatus = h.systemStatus;
  s.customMode = h.customMode;
  switch (s.autopilot) {
    case Autopilot::ArduPilot:
      s.mode = roverModeKind(h.customMode);
      s.modeName = roverModeName(h.customMode);
      break;
    case Autopilot::Px4:
      s.mode = px4ModeKind(h.customMode);
      s.modeName = px4ModeName(h.customMode);
      break;
    case Autopilot::Generic:
      s.mode = genericModeKind(h.customMode);
      s.modeName = genericModeName(h.customMode);
      break;
  }
  return s;
}

std::optional<std::uint32_t> customModeFor(Autopilot autopilot, ModeKind mode) {
  if (autopilot == Autopilot::ArduPilot) {
    switch (mode) {
      case ModeKind::Auto: return static_cast<std::uint32_t>(RoverMode::Auto);
      case ModeKind::Hold: return static_cast<std::uint32_t>(RoverMode::Hold);
      case ModeKind::Manual: return static_cast<std::uint32_t>(RoverMode::Manual);
      case ModeKind::Other: return std::nullopt;
    }
  }
  if (autopilot == Autopilot::Px4) {
    const auto autoSub = [](Px4AutoMode sub) {
      return px4CustomMode(Px4MainMode::Auto, static_cast<std::uint8_t>(sub));
    };
    switch (mode) {
      case ModeKind::Auto: return autoSub(Px4AutoMode::Mission);
      case ModeKind::Hold: return autoSub(Px4AutoMode::Loiter);
      case ModeKind::Manual: return px4CustomMode(Px4MainMode::Manual);
      case ModeKind::Other: return std::nullopt;
    }
  }
  return std::nullopt;
}

std::optional<CommandLong> setModeCommand(Autopilot autopilot, ModeKind mode) {
  const std::optional<std::uint32_t> custom = customModeFor(autopilot, mode);
  if (!custom)
    return std::nullopt;
  CommandLong c;
  c.command = MAV_CMD_DO_SET_MODE;
  c.param1 = MAV_MODE_FLAG_CUSTOM_MODE_ENABLED;
  if (autopilot == Autopilot::ArduPilot) {
    c.param2 = static_cast<float>(*custom);
  } else {
    c.param2 = static_cast<float>(px4Main(*custom));
    c.param3 = static_cast<float>(px4Sub(*custom));
  }
  return c;
}

std::optional<std::uint32_t> requestedCustomMode(Autopilot autopilot, const CommandLong& c) {
  if (c.command != MAV_CMD_DO_SET_MODE ||
      (static_cast<int>(c.param1) & MAV_MODE_FLAG_CUSTOM_MODE_ENABLED) == 0)
    return std::nullopt;
  if (!std::isfinite(c.param2) || c.param2 < 0 || c.param2 > 255)
    return std::nullopt;
  const auto mode = static_cast<std::uint32_t>(std::lround(c.param2));
  if (autopilot == Autopilot::ArduPilot)
    return roverModeName(mode).rfind("mode ", 0) == 0 ? std::nullopt : std::optional(mode);
  if (autopilot == Autopilot::Px4) {
    const auto sub = std::isfinite(c.param3) ? static_cast<std::uint8_t>(std::lround(c.param3)) : 0;
    if (mode < 1 || mode > 7)
      return std::nullopt;
    return px4CustomMode(static_cast<Px4MainMode>(mode), sub);
  }
  return std::nullopt;
}

MissionEncoding missionEncodingFor(Autopilot autopilot, const std::optional<GeoDatum>& datum,
                                   std::optional<MissionFrame> frame) {
  MissionEncoding e;
  e.datum = datum;
  e.homeItem = autopilot == Autopilot::ArduPilot;
  e.frame = frame.value_or(autopilot == Autopilot::Generic ? MissionFrame::Local
                                                           : MissionFrame::Global);
  return e;
}

}  // namespace bd::mav
