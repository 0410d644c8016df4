// SPDX-License-Identifier: MIT
// What the simulated ArduPilot Rover and PX4 vehicles do differently from the generic one: the
// mission receiver's behaviour, the commands (modes, arming, start), the GCS-loss failsafe and
// the telemetry streams. Each behaviour names the autopilot function it imitates (the sources are
// ArduPilot/ardupilot and PX4/PX4-Autopilot; PROTOCOL.md, "Autopilots", has the full table).
#include <algorithm>
#include <cmath>

#include "planner/core/input_error.h"
#include "planner/link/mission_items.h"
#include "planner/vehicle_sim/simulated_vehicle.h"
#include "planner/link/vehicle_telemetry.h"

namespace bd::mav {
namespace {

constexpr std::uint8_t kGcsSystem = 255;  // ArduPilot's SYSID_MYGCS / MAV_GCS_SYSID default

}  // namespace

ReceiverOptions receiverOptionsFor(Autopilot autopilot) {
  ReceiverOptions o;
  using R = ReceiverOptions;
  switch (autopilot) {
    case Autopilot::ArduPilot:
      // MissionItemProtocol: re-request after 1000 ms (update), give up 8000 ms after the last
      // accepted item with OPERATION_CANCELLED and "Mission upload timeout" (upload_timeout_ms,
      // MissionItemProtocol_Waypoints::timeout); requests with MISSION_REQUEST
      // (queued_request_send); a wrong seq is answered INVALID_SEQUENCE, transfer open
      // (handle_mission_item); an item after completion MAV_MISSION_ERROR
      // (GCS_MAVLINK::handle_mission_item); another station DENIED (handle_mission_count);
      // items written to storage as they arrive after a truncate (AP_Mission::truncate,
      // replace_cmd); seq 0 is home (AP_Mission::read_cmd_from_storage); GLOBAL frames only
      // (AP_Mission::mavlink_int_to_mission_cmd).
      o.itemTimeout = 1000;
      o.giveUpAfter = 8000;
      o.finalAckRepeats = 0;
      o.outOfSequence = R::OutOfSequence::NackInvalidSequence;
      o.storage = R::Storage::InPlace;
      o.lateItem = R::LateItem::Error;
      o.cancelAckOnTimeout = true;
      o.timeoutText = "Mission upload timeout";
      o.requestWithMissionRequest = true;
      o.denyOtherUploader = true;
      o.acceptLocalFrame = false;
      o.acceptGlobalFrames = true;
      o.homeAtZero = true;
      o.capacity = 724;  // a 16 KiB storage board: (storage - 4) / 15 bytes per item
      break;
    case Autopilot::Px4:
      // MavlinkMissionManager (mavlink_mission.cpp): re-request every 500 ms
      // (MAVLINK_MISSION_RETRY_TIMEOUT_DEFAULT), "Operation timeout" and no ACK after 5 s
      // (MAVLINK_MISSION_PROTOCOL_TIMEOUT_DEFAULT); out-of-sequence items ignored
      // (handle_mission_item_both); the inactive dataman slot swapped in at the end
      // (update_active_mission); a repeat of the last item ACKed again, any other late item
      // MAV_MISSION_ERROR; 500 items (CONFIG_NUM_MISSION_ITMES_SUPPORTED); GLOBAL frames only
      // (parse_mavlink_mission_item).
      o.itemTimeout = 500;
      o.giveUpAfter = 5000;
      o.finalAckRepeats = 0;
      o.outOfSequence = R::OutOfSequence::Ignore;
      o.storage = R::Storage::SwapWhenComplete;
      o.lateItem = R::LateItem::AckLastElseError;
      o.cancelAckOnTimeout = false;
      o.timeoutText = "Operation timeout";
      o.acceptLocalFrame = false;
      o.acceptGlobalFrames = true;
      o.capacity = 500;
      break;
    case Autopilot::Generic:
      o.acceptGlobalFrames = true;  // through the map's datum, when the vehicle has one
      break;
  }
  return o;
}

ModeKind SimulatedVehicle::autopilotMode() const {
  if (m_options.autopilot != Autopilot::Generic)
    return m_autopilotMode;
  return vehicleStatusOf(heartbeat()).mode;
}

std::string SimulatedVehicle::missionCompleteText() const {
  switch (m_options.autopilot) {
    case Autopilot::ArduPilot:
      return "Mission Complete";  // ModeAuto::exit_mission
    case Autopilot::Px4:
      return "Mission finished, loitering";  // navigator, MissionBase::setEndOfMissionItems
    case Autopilot::Generic:
      break;
  }
  return "Mission complete: " + std::to_string(m_active.size()) + " waypoints";
}

// ---- commands ----

// Rover/GCS_MavLink_Rover.cpp handle_command_int_packet and GCS_Common.cpp.
SimulatedVehicle::CommandResult SimulatedVehicle::executeArduPilot(const CommandLong& c) {
  switch (c.command) {
    case MAV_CMD_MISSION_START:
      // "first-item/last item not supported": DENIED; otherwise set_mode(AUTO), never arms.
      if (c.param1 != 0.0f || c.param2 != 0.0f)
        return {MAV_RESULT_DENIED, "Mission start: first/last item not supported"};
      return setAutopilotMode(ModeKind::Auto);
    case MAV_CMD_DO_SET_MODE: {
      // handle_command_do_set_mode -> _set_mode_common: custom mode or DENIED; unknown FAILED.
      if ((static_cast<int>(c.param1) & MAV_MODE_FLAG_CUSTOM_MODE_ENABLED) == 0)
        return {MAV_RESULT_DENIED, "Set mode: only custom modes"};
      const std::optional<std::uint32_t> mode = requestedCustomMode(Autopilot::ArduPilot, c);
      const ModeKind kind = mode ? vehicleStatusOf(Heartbeat{*mode, MAV_TYPE_GROUND_ROVER,
                                                            MAV_AUTOPILOT_ARDUPILOTMEGA})
                                       .mode
                                 : ModeKind::Other;
      if (kind == ModeKind::Other)
        return {MAV_RESULT_FAILED, "Set mode: mode not simulated"};
      return setAutopilotMode(kind);
    }
    case MAV_CMD_COMPONENT_ARM_DISARM:
      if (c.param1 == 1.0f)
        return armForAutopilot();
      if (c.param1 != 0.0f)
        return {MAV_RESULT_UNSUPPORTED, ""};
      if (!m_armed)
        return {};
      if (c.param2 == kForceDisarmMagic)
        emergencyStop();
      else
        stopAndHold();
      // AP_Arming_Rover::disarm: the mission is reset unless in AUTO.
      if (m_autopilotMode != ModeKind::Auto)
        m_started = false;
      statusText(MAV_SEVERITY_INFO, "Throttle disarmed");
      return {};
    case MAV_CMD_DO_SET_MISSION_CURRENT: {
      // GCS_MAVLINK::handle_command_do_set_mission_current: param1 the seq, invalid: DENIED.
      const int seq = std::isfinite(c.param1) ? static_cast<int>(std::lround(c.param1)) : -1;
      const int count = static_cast<int>(missionPath().size());
      if (seq < 0 || seq > count)
        return {MAV_RESULT_DENIED, ""};
      // The next AUTO drives from this item (AP_Mission::set_current_cmd; 0 means 1).
      const std::size_t index = static_cast<std::size_t>(std::max(seq, 1) - 1);
      if (m_started && m_mode != VehicleMode::Finished)
        m_pendingFirst = index;
      else
        m_startFrom = index;
      if (m_mode == VehicleMode::Finished) {
        m_started = false;
        m_mode = VehicleMode::Idle;
      }
      return {};
    }
    case MAV_CMD_SET_MESSAGE_INTERVAL:
      return setMessageInterval(c);
    default:
      // DO_PAUSE_CONTINUE among them: no case in Rover's or the common handler.
      return {MAV_RESULT_UNSUPPORTED, ""};
  }
}

// src/modules/commander/Commander.cpp handle_command.
SimulatedVehicle::CommandResult SimulatedVehicle::executePx4(const CommandLong& c) {
  switch (c.command) {
    case MAV_CMD_MISSION_START: {
      // Switches to AUTO MISSION and arms; param1 the first item (-1: the current one).
      const std::vector<Point2> path = missionPath();
      const int first = std::isfinite(c.param1) ? static_cast<int>(std::lround(c.param1)) : -2;
      if (path.empty() || first < -1 || first >= static_cast<int>(path.size()))
        return {MAV_RESULT_DENIED, "Mission start denied"};
      if (!m_options.prearmFailure.empty())
        return {MAV_RESULT_TEMPORARILY_REJECTED, "Preflight Fail: " + m_options.prearmFailure};
      m_autopilotMode = ModeKind::Auto;
      m_armed = true;
      if (first >= 0 && m_mode != VehicleMode::Driving) {
        m_started = false;
        return startMission(first);
      }
      applyAutopilotState();
      return {};
    }
    case MAV_CMD_DO_SET_MODE: {
      const std::optional<std::uint32_t> mode = requestedCustomMode(Autopilot::Px4, c);
      if (!mode)
        return {MAV_RESULT_DENIED, ""};
      const ModeKind kind =
          vehicleStatusOf(Heartbeat{*mode, MAV_TYPE_GROUND_ROVER, MAV_AUTOPILOT_PX4}).mode;
      if (kind == ModeKind::Other)
        return {MAV_RESULT_TEMPORARILY_REJECTED, "Set mode: mode not simulated"};
      return setAutopilotMode(kind);
    }
    case MAV_CMD_COMPONENT_ARM_DISARM:
      if (c.param1 == 1.0f)
        return armForAutopilot();
      if (c.param1 != 0.0f)
        return {MAV_RESULT_DENIED, ""};
      if (c.param2 == kForceDisarmMagic)
        emergencyStop();
      else if (m_armed)
        stopAndHold();
      return {};
    case MAV_CMD_SET_MESSAGE_INTERVAL:
      return setMessageInterval(c);
    default:
      return {MAV_RESULT_UNSUPPORTED, ""};
  }
}

SimulatedVehicle::CommandResult SimulatedVehicle::setAutopilotMode(ModeKind mode) {
  if (mode == ModeKind::Auto && missionPath().empty()) {
    // ArduPilot ModeAuto::_enter; PX4 refuses a mission mode without a valid mission.
    return {m_options.autopilot == Autopilot::ArduPilot ? MAV_RESULT_FAILED
                                                        : MAV_RESULT_TEMPORARILY_REJECTED,
            "No Mission. Can't set AUTO."};
  }
  // Entering AUTO resumes an interrupted mission and restarts a finished one
  // (AP_Mission::start_or_resume with MIS_RESTART 0; PX4's mission resumes likewise).
  if (mode == ModeKind::Auto && m_autopilotMode != ModeKind::Auto &&
      m_mode == VehicleMode::Finished)
    m_started = false;
  m_autopilotMode = mode;
  applyAutopilotState();
  return {};
}

SimulatedVehicle::CommandResult SimulatedVehicle::armForAutopilot() {
  if (m_armed)
    return {};
  if (!m_options.prearmFailure.empty()) {
    // ArduPilot: AP_Arming::check_failed "PreArm: %s" (CRITICAL) and FAILED; PX4: "Preflight
    // Fail: ..." and TEMPORARILY_REJECTED.
    if (m_options.autopilot == Autopilot::ArduPilot) {
      statusText(MAV_SEVERITY_CRITICAL, "PreArm: " + m_options.prearmFailure);
      return {MAV_RESULT_FAILED, ""};
    }
    return {MAV_RESULT_TEMPORARILY_REJECTED, "Preflight Fail: " + m_options.prearmFailure};
  }
  m_armed = true;
  if (m_options.autopilot == Autopilot::ArduPilot)
    statusText(MAV_SEVERITY_INFO, "Throttle armed");  // AP_Arming_Rover::arm
  applyAutopilotState();
  return {};
}

// Drives when armed in the mission mode, stops otherwise: the autopilots' mode and arming are
// independent, and the mission goes on from its current item (AP_Arming_Rover::disarm keeps it
// in AUTO).
void SimulatedVehicle::applyAutopilotState() {
  const bool drive = m_armed && m_autopilotMode == ModeKind::Auto;
  if (drive && m_mode != VehicleMode::Driving && m_mode != VehicleMode::Finished) {
    if (const CommandResult r = resumeFromCurrent(); r.result != MAV_RESULT_ACCEPTED)
      statusText(MAV_SEVERITY_WARNING, r.reason);
  } else if (!drive && m_mode == VehicleMode::Driving) {
    pause();
  }
}

SimulatedVehicle::CommandResult SimulatedVehicle::setMessageInterval(const CommandLong& c) {
  // ArduPilot handle_command_set_message_interval: param3 must be 0; an id it does not stream is
  // DENIED (ODOMETRY among them); -1 stops, 0 restores the default. PX4 refuses HEARTBEAT.
  if (m_options.autopilot == Autopilot::ArduPilot && c.param3 != 0.0f)
    return {MAV_RESULT_DENIED, ""};
  const auto id = static_cast<std::uint32_t>(std::lround(c.param1));
  const auto stream = std::find_if(m_streams.begin(), m_streams.end(),
                                   [id](const Stream& s) { return s.id == id; });
  if (stream == m_streams.end())
    return {m_options.autopilot == Autopilot::Px4 ? MAV_RESULT_FAILED : MAV_RESULT_DENIED, ""};
  const double us = c.param2;
  if (us == -1.0) {
    stream->interval = 0;
  } else if (us == 0.0) {
    stream->interval = defaultInterval(id);
  } else if (us > 0.0 && std::isfinite(us)) {
    stream->interval = std::clamp<Millis>(std::llround(us / 1000.0), 1, 60000);
  } else {
    return {MAV_RESULT_DENIED, ""};
  }
  stream->next = m_wallNow;  // the new rate from now on
  return {};
}

Millis SimulatedVehicle::defaultInterval(std::uint32_t id) const {
  // ArduPilot Rover: every stream group at 1 Hz (AP_MAV_DEFAULT_STREAM_RATE_*); PX4's normal
  // mode: GLOBAL_POSITION_INT 5 Hz, ATTITUDE 15 Hz, LOCAL_POSITION_NED 1 Hz (mavlink_main.cpp).
  if (m_options.autopilot == Autopilot::Px4) {
    if (id == 33)
      return 200;
    if (id == 30)
      return 67;
  }
  return 1000;
}

void SimulatedVehicle::setDefaultStreams() {
  if (m_options.autopilot == Autopilot::Generic)
    return;
  for (std::uint32_t id : {30u, 32u, 33u})  // ATTITUDE, LOCAL_POSITION_NED, GLOBAL_POSITION_INT
    m_streams.push_back({id, defaultInterval(id), 0});
}

Millis SimulatedVehicle::messageInterval(std::uint32_t id) const {
  if (m_options.autopilot == Autopilot::Generic)
    return id == 331 || id == 32 ? kPosePeriod : 0;
  for (const Stream& s : m_streams)
    if (s.id == id)
      return s.interval;
  return 0;
}

void SimulatedVehicle::sendAutopilotTelemetry(Millis now) {
  const auto timeBootMs = static_cast<std::uint32_t>(std::llround(simulatedTime() * 1000));
  for (Stream& s : m_streams) {
    if (s.interval <= 0 || now < s.next)
      continue;
    while (s.next <= now)
      s.next += s.interval;
    if (s.id == 33) {
      m_outbox.push_back(globalPositionOf(m_pose, m_velocity, *m_plane, timeBootMs));
    } else if (s.id == 30) {
      m_outbox.push_back(attitudeOf(m_pose, m_velocity, *m_plane, timeBootMs));
    } else if (s.id == 32) {
      // In NED at the EKF origin (the datum): the map turned by its heading.
      const double h = m_options.datum->heading * M_PI / 180.0;
      const double east = m_pose.x * std::cos(h) + m_pose.y * std::sin(h);
      const double north = -m_pose.x * std::sin(h) + m_pose.y * std::cos(h);
      LocalPositionNed p;
      p.timeBootMs = timeBootMs;
      p.x = static_cast<float>(north);
      p.y = static_cast<float>(east);
      m_outbox.push_back(p);
    }
  }
}

// ---- the GCS-loss failsafe ----

void SimulatedVehicle::onGroundStationHeartbeat(const Heartbeat& h, std::uint8_t fromSystem,
                                                Millis now) {
  // ArduPilot counts the GCS by its sysid only (GCS::sysid_is_gcs); PX4 and the generic vehicle
  // by MAV_TYPE_GCS.
  const bool gcs = m_options.autopilot == Autopilot::ArduPilot ? fromSystem == kGcsSystem
                                                               : h.type == MAV_TYPE_GCS;
  if (!gcs || fromSystem == m_options.system)
    return;
  m_lastGcsHeartbeat = now;
  if (!m_failsafe)
    return;
  m_failsafe = false;  // the mode is not restored (Rover::failsafe_trigger)
  const char* text = m_options.autopilot == Autopilot::Px4 ? "GCS connection regained"
                                                           : "GCS Failsafe Cleared";
  record(VehicleEvent::Kind::Failsafe, text);
}

void SimulatedVehicle::checkGcsFailsafe(Millis now) {
  if (m_options.gcsFailsafeTimeout <= 0.0 || m_failsafe || !m_lastGcsHeartbeat)
    return;  // never seen a GCS: never fail safe for not seeing it (Rover::gcs_failsafe_check)
  if (static_cast<double>(now - *m_lastGcsHeartbeat) < m_options.gcsFailsafeTimeout * 1000.0)
    return;
  m_failsafe = true;
  const char* text = m_options.autopilot == Autopilot::Px4 ? "Connection to ground station lost"
                     : m_options.autopilot == Autopilot::ArduPilot
                         ? "GCS Failsafe"
                         : "GCS lost: holding";
  record(VehicleEvent::Kind::Failsafe, text, -1, MAV_SEVERITY_WARNING);
  // FS_ACTION Hold (ArduPilot's default action); the generic vehicle pauses.
  if (m_options.autopilot == Autopilot::Generic)
    pause();
  else
    setAutopilotMode(ModeKind::Hold);
}

}  // namespace bd::mav
