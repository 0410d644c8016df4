// SPDX-License-Identifier: MIT
// What the station must know of the vehicle's autopilot: which one it is (HEARTBEAT.autopilot),
// how its HEARTBEAT says armed and mode, how to ask it for a mode, and how a mission must be
// encoded for it. Shared by the station (MissionControl) and the simulator, which imitates each
// autopilot (PROTOCOL.md, "Autopilots"; every value below is cited there from the autopilot's
// source).
//
// - ArduPilot Rover (MAV_AUTOPILOT_ARDUPILOTMEGA, 3): custom_mode is the Rover mode number
//   (Rover/mode.h: MANUAL 0, HOLD 4, AUTO 10, ...); a mode is asked for with MAV_CMD_DO_SET_MODE
//   (param1 MAV_MODE_FLAG_CUSTOM_MODE_ENABLED, param2 the mode number); seq 0 of a mission is home.
// - PX4 (MAV_AUTOPILOT_PX4, 12): custom_mode packs main_mode in bits 16-23 and sub_mode in bits
//   24-31 (src/modules/commander/px4_custom_mode.h); AUTO (4) with sub mode MISSION (4) drives the
//   mission, AUTO LOITER (3) holds; DO_SET_MODE takes param2 main mode, param3 sub mode.
// - Generic (anything else, our simulator's default): PROTOCOL.md's own command set
//   (MISSION_START, DO_PAUSE_CONTINUE) and custom_mode = the simulator's VehicleMode.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "planner/link/messages.h"
#include "planner/link/mission_items.h"

namespace bd::mav {

enum class Autopilot { Generic, ArduPilot, Px4 };
const char* autopilotName(Autopilot autopilot);  // "generic", "ardupilot", "px4"
// "ardupilot" | "px4" | "generic"; nullopt for anything else.
std::optional<Autopilot> parseAutopilot(const std::string& name);
Autopilot autopilotOf(const Heartbeat& heartbeat);
std::uint8_t heartbeatAutopilotOf(Autopilot autopilot);  // MAV_AUTOPILOT_*

// A HEARTBEAT from a vehicle's autopilot, not from a ground station, a gimbal, a camera or a
// companion computer: autopilot != MAV_AUTOPILOT_INVALID and a vehicle type (PROTOCOL.md).
bool isAutopilotHeartbeat(const Heartbeat& heartbeat);

// The mode as far as the station cares.
enum class ModeKind {
  Auto,    // driving the mission (ArduPilot AUTO, PX4 AUTO MISSION, generic Driving)
  Hold,    // standing still under control (ArduPilot HOLD, PX4 AUTO LOITER, generic Paused / Holding)
  Manual,  // a person drives (ArduPilot MANUAL, PX4 MANUAL)
  Other,   // any other mode (ArduPilot RTL, PX4 POSCTL, generic Idle / Finished, ...)
};

// The generic simulator's custom_mode values (SimulatedVehicle's VehicleMode).
enum class GenericMode : std::uint32_t {
  Idle = 0,
  Driving = 1,
  Paused = 2,
  Holding = 3,
  EmergencyStopped = 4,
  Finished = 5
};

// ArduPilot Rover mode numbers (Rover/mode.h, enum class Mode::Number).
enum class RoverMode : std::uint32_t {
  Manual = 0,
  Acro = 1,
  Steering = 3,
  Hold = 4,
  Loiter = 5,
  Follow = 6,
  Simple = 7,
  Dock = 8,
  Circle = 9,
  Auto = 10,
  Rtl = 11,
  SmartRtl = 12,
  Guided = 15,
  Initialising = 16,
};

// PX4 main and AUTO sub modes (px4_custom_mode.h).
enum class Px4MainMode : std::uint8_t {
  Manual = 1,
  Altctl = 2,
  Posctl = 3,
  Auto = 4,
  Acro = 5,
  Offboard = 6,
  Stabilized = 7
};
enum class Px4AutoMode : std::uint8_t {
  Ready = 1,
  Takeoff = 2,
  Loiter = 3,
  Mission = 4,
  Rtl = 5,
  Land = 6
};
std::uint32_t px4CustomMode(Px4MainMode main, std::uint8_t sub = 0);

// What a HEARTBEAT says.
struct VehicleStatus {
  Autopilot autopilot = Autopilot::Generic;
  bool armed = false;
  ModeKind mode = ModeKind::Other;
  std::string modeName;  // "AUTO", "HOLD", "AUTO MISSION", "Driving", "mode 7", ...
  std::uint8_t systemStatus = MAV_STATE_UNINIT;
  std::uint32_t customMode = 0;
  friend bool operator==(const VehicleStatus&, const VehicleStatus&) = default;
};
VehicleStatus vehicleStatusOf(const Heartbeat& heartbeat);

// The custom_mode that means `mode` on this autopilot (for the simulator's HEARTBEAT and the
// station's DO_SET_MODE); nullopt where the autopilot has no such mode to ask for (generic).
std::optional<std::uint32_t> customModeFor(Autopilot autopilot, ModeKind mode);
// MAV_CMD_DO_SET_MODE asking for `mode`, in the autopilot's parameters; nullopt for generic.
std::optional<CommandLong> setModeCommand(Autopilot autopilot, ModeKind mode);
// The mode a DO_SET_MODE asks for, read as the autopilot reads it (the simulator's side); nullopt
// when the parameters name no mode of that autopilot.
std::optional<std::uint32_t> requestedCustomMode(Autopilot autopilot, const CommandLong& command);

// How a mission must be encoded for the autopilot: ArduPilot and PX4 take global waypoints only
// (and ArduPilot a home item at seq 0); the generic vehicle takes local NED. `frame` overrides
// the choice (--frame); a global frame without a datum is refused by encodeMission.
MissionEncoding missionEncodingFor(Autopilot autopilot, const std::optional<GeoDatum>& datum,
                                   std::optional<MissionFrame> frame = std::nullopt);

}  // namespace bd::mav
