// SPDX-License-Identifier: MIT
// Over 500 lines on purpose: the simulated vehicle is one state machine (mission storage, arming,
// modes, the tick that drives the unicycle, the telemetry it streams) whose transitions read each
// other's state; simulated_autopilot.cpp holds what differs for ArduPilot and PX4.
#include "planner/vehicle_sim/simulated_vehicle.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "planner/core/input_error.h"
#include "planner/link/mission_items.h"
#include "planner/link/vehicle_telemetry.h"
#include "planner/tracking/tracking_step.h"
#include "planner/tracking/unicycle.h"

namespace bd::mav {

namespace {

// minimal.xml MAV_MODE_FLAG.
constexpr std::uint8_t kModeFlagCustomModeEnabled = 1;
constexpr std::uint8_t kModeFlagAutoEnabled = 4;
constexpr std::uint8_t kModeFlagSafetyArmed = 128;
// common.xml MISSION_STATE and MISSION_CURRENT.mission_mode.
constexpr std::uint8_t kMissionStateNoMission = 1;
constexpr std::uint8_t kMissionStateNotStarted = 2;
constexpr std::uint8_t kMissionStateActive = 3;
constexpr std::uint8_t kMissionStatePaused = 4;
constexpr std::uint8_t kMissionStateComplete = 5;
constexpr std::uint8_t kMissionModeInMission = 1;
constexpr std::uint8_t kMissionModeSuspended = 2;
// STATUSTEXT carries at most 50 bytes.
constexpr std::size_t kStatusTextLength = 50;

bool sameRequest(const CommandLong& a, const CommandLong& b) {
  CommandLong x = a, y = b;
  x.confirmation = y.confirmation = 0;
  return x == y;
}

void requirePositive(double value, const char* what) {
  if (!std::isfinite(value) || value <= 0.0)
    throw InputError(std::string(what) + " must be positive, got " + std::to_string(value));
}

}  // namespace

const char* vehicleModeName(VehicleMode mode) {
  switch (mode) {
    case VehicleMode::Idle:
      return "Idle";
    case VehicleMode::Driving:
      return "Driving";
    case VehicleMode::Paused:
      return "Paused";
    case VehicleMode::Holding:
      return "Holding";
    case VehicleMode::EmergencyStopped:
      return "EmergencyStopped";
    case VehicleMode::Finished:
      return "Finished";
  }
  return "?";
}

SimulatedVehicle::SimulatedVehicle(VehicleOptions options)
    : m_options(std::move(options)),
      m_controller(m_options.gains, m_options.profile),
      m_receiver(m_options.system, m_options.component,
                 m_options.receiver.value_or(receiverOptionsFor(m_options.autopilot))),
      m_pose(m_options.initialPose.value_or(Pose2{})) {
  requirePositive(m_options.speedFactor, "speed factor");
  if (m_options.autopilot != Autopilot::Generic && !m_options.datum)
    throw InputError(std::string("the ") + autopilotName(m_options.autopilot) +
                     " vehicle takes global waypoints only: it needs the map's geodetic datum "
                     "(a map with one, or --datum LAT,LON[,HEADING])");
  if (m_options.datum)
    m_plane.emplace(*m_options.datum);
  setDefaultStreams();
  // ArduPilot reads seq 0 back as its home (AP_Mission::read_cmd_from_storage): where the robot
  // stands when the simulator starts, as a NAV_WAYPOINT in MAV_FRAME_GLOBAL.
  if (m_options.autopilot == Autopilot::ArduPilot) {
    MissionEncoding global;
    global.frame = MissionFrame::Global;
    global.datum = m_options.datum;
    MissionItemInt home = encodeMission({Point2{m_pose.x, m_pose.y}}, global).front();
    home.frame = MAV_FRAME_GLOBAL;
    home.current = 0;
    m_receiver.setHome(home);
  }
  if (!std::isfinite(m_options.gcsFailsafeTimeout) || m_options.gcsFailsafeTimeout < 0.0)
    throw InputError("GCS failsafe timeout must be zero or positive");
  if (!std::isfinite(m_pose.x) || !std::isfinite(m_pose.y) || !std::isfinite(m_pose.theta))
    throw InputError("initial pose must be finite");
  if (!m_options.initialPose) {
    if (const auto& p = m_options.initialPosition) {
      if (!std::isfinite(p->x) || !std::isfinite(p->y))
        throw InputError("initial position must be finite");
      m_pose.x = p->x;
      m_pose.y = p->y;
    }
    m_placePosition = !m_options.initialPosition;
    m_placeHeading = true;
  }
  requirePositive(m_options.reachTolerance, "reach tolerance");
  requirePositive(m_options.goalTolerance, "goal tolerance");
  if (!std::isfinite(m_options.settleTime) || m_options.settleTime < 0.0)
    throw InputError("settle time must be zero or positive");
  if (m_options.map)
    m_map.emplace(*m_options.map);
}

// ---- time and physics ----

void SimulatedVehicle::handle(const Message& message, std::uint8_t fromSystem,
                              std::uint8_t fromComponent, Millis now) {
  advance(now);
  if (const auto* command = std::get_if<CommandLong>(&message))
    onCommand(*command, fromSystem, fromComponent);
  else if (const auto* heartbeat = std::get_if<Heartbeat>(&message))
    onGroundStationHeartbeat(*heartbeat, fromSystem, now);
  else if (const auto* setup = std::get_if<SetupSigning>(&message))
    onSigningSetup(*setup);
  else
    m_receiver.handle(message, fromSystem, fromComponent, now);
  takeReceiverOutput();
  publishMissionCurrentIfChanged(now);
}

void SimulatedVehicle::tick(Millis now) {
  advance(now);
  m_receiver.tick(now);
  takeReceiverOutput();
  checkGcsFailsafe(now);
  publishMissionCurrentIfChanged(now);
  sendTelemetry(now);
}

void SimulatedVehicle::advance(Millis now) {
  m_wallNow = now;
  if (!m_epoch) {
    m_epoch = now;
    m_nextHeartbeat = m_nextPose = m_nextMissionCurrent = now;
    for (Stream& stream : m_streams)
      stream.next = now;
  }
  // Whole steps of simulated time since the epoch; the tiny slack keeps 30 ms x 1.0 from flooring
  // to 2.999... steps.
  const double stepMs = kPhysicsStep * 1000.0;
  const auto target = static_cast<std::int64_t>(
      std::floor(static_cast<double>(now - *m_epoch) * m_options.speedFactor / stepMs + 1e-9));
  while (m_steps < target) {
    step();
    publishMissionCurrentIfChanged(now);
  }
}

void SimulatedVehicle::step() {
  switch (m_mode) {
    case VehicleMode::Driving:
      if (!m_tracking && atRest()) {
        if (const auto error = beginReference(m_pendingFirst)) {
          m_mode = VehicleMode::Holding;
          record(VehicleEvent::Kind::Failed, "Mission failed: " + *error, -1, MAV_SEVERITY_ERROR);
        }
      }
      if (m_tracking)
        trackStep();
      else
        brakeStep();
      break;
    case VehicleMode::Paused:
    case VehicleMode::Holding:
    case VehicleMode::Finished:
      brakeStep();
      break;
    case VehicleMode::Idle:
    case VehicleMode::EmergencyStopped:
      m_velocity = {};
      break;
  }
  const Pose2 before = m_pose;
  m_pose = rk4Step(m_pose, m_velocity.v, m_velocity.w, kPhysicsStep);
  ++m_steps;
  if (m_mode == VehicleMode::Driving && m_tracking)
    afterMove();
  else if (m_brakingOnReference)
    afterBrakingMove(before);
}

void SimulatedVehicle::trackStep() {
  if (m_reference.trajectory.empty()) {  // already standing on every remaining waypoint
    m_velocity = {};
    return;
  }
  const double t = static_cast<double>(m_steps - m_referenceStart) * kPhysicsStep;
  m_velocity =
      controlStep(m_controller, m_reference.trajectory, t, m_pose, m_velocity, kPhysicsStep)
          .command;
}

// Decelerate at the profile's full acceleration limits (not the reference's share of them),
// v and w in proportion, so the robot stays on its current arc while it stops.
void SimulatedVehicle::brakeStep() {
  const double dv = m_options.profile.maxLinearAcceleration * kPhysicsStep;
  const double dw = m_options.profile.maxAngularAcceleration * kPhysicsStep;
  const double steps = std::max(std::abs(m_velocity.v) / dv, std::abs(m_velocity.w) / dw);
  if (steps <= 1.0) {
    m_velocity = {};
    return;
  }
  const double keep = 1.0 - 1.0 / steps;
  m_velocity = {m_velocity.v * keep, m_velocity.w * keep};
}

// After a tracking step: the waypoints passed, and whether the mission is over.
void SimulatedVehicle::afterMove() {
  const ReferenceTrajectory& trajectory = m_reference.trajectory;
  const double t = static_cast<double>(m_steps - m_referenceStart) * kPhysicsStep;
  const TrajectorySample r = trajectory.empty() ? TrajectorySample{} : trajectory.at(t);
  reportReached(m_progress.update(r.s, m_pose));
  if (!m_progress.done() || t < trajectory.duration())
    return;
  const Point2 goal = m_active.back();
  const bool settled = std::hypot(m_pose.x - goal.x, m_pose.y - goal.y) <= m_options.goalTolerance;
  if (settled || trajectory.empty() || t >= trajectory.duration() + m_options.settleTime)
    finish();
}

void SimulatedVehicle::afterBrakingMove(const Pose2& before) {
  m_braked += std::hypot(m_pose.x - before.x, m_pose.y - before.y);
  reportReached(m_progress.updateWhileBraking(m_pose, m_braked));
  m_pendingFirst = m_progress.next();
  if (atRest() && m_mode != VehicleMode::Driving)
    m_brakingOnReference = false;  // standing: continue starts from here
}

void SimulatedVehicle::reportReached(const std::vector<std::size_t>& seqs) {
  for (std::size_t index : seqs) {
    const std::uint16_t seq = wireSeq(index);
    m_outbox.push_back(MissionItemReached{seq});
    record(VehicleEvent::Kind::Reached, "Reached waypoint " + std::to_string(seq), seq,
           MAV_SEVERITY_DEBUG);
  }
}

void SimulatedVehicle::finish() {
  m_mode = VehicleMode::Finished;
  m_tracking = false;
  // PX4 holds when the mission ends (Commander::checkForMissionUpdate); ArduPilot stays in AUTO
  // and stops (ModeAuto::exit_mission, MIS_DONE_BEHAVE 0).
  if (m_options.autopilot == Autopilot::Px4)
    m_autopilotMode = ModeKind::Hold;
  record(VehicleEvent::Kind::Finished, missionCompleteText(), -1,
         m_options.autopilot == Autopilot::ArduPilot ? MAV_SEVERITY_NOTICE : MAV_SEVERITY_INFO);
}

std::uint16_t SimulatedVehicle::wireSeq(std::size_t pathIndex) const {
  return static_cast<std::uint16_t>(seqOfPathIndex(static_cast<int>(pathIndex), missionEncoding()));
}

MissionEncoding SimulatedVehicle::missionEncoding() const {
  MissionEncoding e = missionEncodingFor(m_options.autopilot, m_options.datum);
  e.targetSystem = m_options.system;
  e.targetComponent = m_options.component;
  return e;
}

// The accepted mission's path points in the map frame (the home item left out).
std::vector<Point2> SimulatedVehicle::missionPath() const {
  return decodeMissionPath(m_receiver.mission(), missionEncoding());
}

// A reference from the robot's pose through the active mission's waypoints from `first` on;
// the error when none can be built.
std::optional<std::string> SimulatedVehicle::beginReference(std::size_t first) {
  const std::vector<Point2> rest(m_active.begin() + static_cast<std::ptrdiff_t>(first),
                                 m_active.end());
  try {
    m_reference = buildMissionReference(m_pose, rest, m_options.profile, m_options.trajectory,
                                        m_map ? &*m_map : nullptr);
  } catch (const InputError& e) {
    m_tracking = false;
    return std::string(e.what());
  }
  m_progress =
      WaypointProgress(m_reference, first,
                       std::vector<double>(m_tolerance.begin() + static_cast<std::ptrdiff_t>(first),
                                           m_tolerance.end()));
  m_referenceStart = m_steps;
  m_tracking = true;
  m_brakingOnReference = false;
  return std::nullopt;
}

// ---- commands ----

void SimulatedVehicle::onCommand(const CommandLong& command, std::uint8_t fromSystem,
                                 std::uint8_t fromComponent) {
  if ((command.targetSystem != 0 && command.targetSystem != m_options.system) ||
      (command.targetComponent != 0 && command.targetComponent != m_options.component))
    return;
  // A resend (confirmation > 0) of the command just executed means its ACK was lost: answer again,
  // do not act twice (a second start would restart the mission).
  const bool resend =
      command.confirmation > 0 && m_lastCommand && m_lastCommand->system == fromSystem &&
      m_lastCommand->component == fromComponent && sameRequest(m_lastCommand->command, command);
  const CommandResult result = resend ? m_lastCommand->result : execute(command);
  // The reason goes out before the ACK, as the autopilots send their checks' texts while they
  // run the command (AP_Arming::check_failed; PX4's arming checks).
  if (!result.reason.empty() && !resend)
    record(VehicleEvent::Kind::Refused, result.reason, -1, MAV_SEVERITY_WARNING);
  CommandAck ack;
  ack.command = command.command;
  ack.result = result.result;
  ack.targetSystem = fromSystem;
  ack.targetComponent = fromComponent;
  m_outbox.push_back(ack);
  m_lastCommand = LastCommand{command, fromSystem, fromComponent, result};
}

SimulatedVehicle::CommandResult SimulatedVehicle::execute(const CommandLong& c) {
  if (m_options.autopilot == Autopilot::ArduPilot)
    return executeArduPilot(c);
  if (m_options.autopilot == Autopilot::Px4)
    return executePx4(c);
  switch (c.command) {
    case MAV_CMD_MISSION_START:
      return startMission(static_cast<int>(std::lround(c.param1)));
    case MAV_CMD_DO_PAUSE_CONTINUE:
      if (c.param1 == 0.0f)
        return pause();
      if (c.param1 == 1.0f)
        return resume();
      return {MAV_RESULT_DENIED, "Pause/continue: param1 must be 0 or 1"};
    case MAV_CMD_COMPONENT_ARM_DISARM:
      if (c.param1 == 1.0f) {
        m_armed = true;
        return {};
      }
      if (c.param1 != 0.0f)
        return {MAV_RESULT_DENIED, "Arm/disarm: param1 must be 0 or 1"};
      return c.param2 == kForceDisarmMagic ? emergencyStop() : stopAndHold();
    default:
      return {MAV_RESULT_UNSUPPORTED, "Command " + std::to_string(c.command) + " unsupported"};
  }
}

SimulatedVehicle::CommandResult SimulatedVehicle::startMission(int first) {
  const std::vector<MissionItemInt>& mission = m_receiver.mission();
  const MissionEncoding encoding = missionEncoding();
  std::vector<Point2> active;
  try {
    active = missionPath();
  } catch (const InputError& e) {
    return {MAV_RESULT_DENIED, std::string("Start denied: ") + e.what()};
  }
  if (active.empty())
    return {MAV_RESULT_DENIED, "Start denied: no mission"};
  if (m_receiver.receiving())
    return {MAV_RESULT_TEMPORARILY_REJECTED, "Start rejected: upload in progress"};
  if (m_mode == VehicleMode::Driving)
    return {MAV_RESULT_TEMPORARILY_REJECTED, "Start rejected: driving, pause or stop first"};
  if (first < 0 || first >= static_cast<int>(active.size()))
    return {MAV_RESULT_DENIED, "Start denied: no item " + std::to_string(first)};
  std::vector<double> tolerance;
  for (const MissionItemInt& item : mission)
    if (pathIndexOfSeq(item.seq, encoding) >= 0)
      tolerance.push_back(item.param2 > 0.0f ? item.param2 : m_options.reachTolerance);
  std::swap(m_active, active);
  std::swap(m_tolerance, tolerance);
  // Built now even when the robot still moves, so a bad mission is denied at once; a moving robot
  // brakes to rest first and the reference is rebuilt from where it stops.
  if (const auto error = beginReference(static_cast<std::size_t>(first))) {
    std::swap(m_active, active);
    std::swap(m_tolerance, tolerance);
    return {MAV_RESULT_DENIED, "Start denied: " + *error};
  }
  m_tracking = atRest();
  m_pendingFirst = static_cast<std::size_t>(first);
  m_started = true;
  m_armed = true;
  m_mode = VehicleMode::Driving;
  record(VehicleEvent::Kind::Started, "Mission started: " + std::to_string(m_active.size()) +
                                          " waypoints, from " + std::to_string(first));
  return {};
}

SimulatedVehicle::CommandResult SimulatedVehicle::pause() {
  if (m_mode == VehicleMode::Paused)
    return {};
  if (m_mode != VehicleMode::Driving)
    return {MAV_RESULT_DENIED, "Pause denied: not driving"};
  if (m_tracking) {
    m_pendingFirst = m_progress.next();
    m_brakingOnReference = true;
    m_braked = 0.0;
  }
  m_tracking = false;
  m_mode = VehicleMode::Paused;
  record(VehicleEvent::Kind::Paused, "Paused before waypoint " + std::to_string(m_pendingFirst));
  return {};
}

SimulatedVehicle::CommandResult SimulatedVehicle::resume() {
  if (m_mode == VehicleMode::Driving)
    return {};
  if (m_mode != VehicleMode::Paused)
    return {MAV_RESULT_DENIED, "Continue denied: not paused"};
  if (m_pendingFirst >= m_active.size()) {  // paused while settling on the last waypoint
    finish();
    return {};
  }
  if (atRest()) {
    if (const auto error = beginReference(m_pendingFirst))
      return {MAV_RESULT_DENIED, "Continue denied: " + *error};
  }
  m_mode = VehicleMode::Driving;
  record(VehicleEvent::Kind::Continued, "Continuing to waypoint " + std::to_string(m_pendingFirst));
  return {};
}

SimulatedVehicle::CommandResult SimulatedVehicle::stopAndHold() {
  m_armed = false;
  if (m_mode == VehicleMode::EmergencyStopped)
    return {};
  if (m_tracking)
    m_pendingFirst = m_progress.next();
  m_tracking = false;
  m_brakingOnReference = false;
  m_mode = VehicleMode::Holding;
  record(VehicleEvent::Kind::Stopped, "Stopped: holding, mission ended");
  return {};
}

SimulatedVehicle::CommandResult SimulatedVehicle::emergencyStop() {
  if (m_tracking)
    m_pendingFirst = m_progress.next();  // where a resume drives on to
  m_velocity = {};
  m_tracking = false;
  m_brakingOnReference = false;
  m_armed = false;
  m_mode = VehicleMode::EmergencyStopped;
  record(VehicleEvent::Kind::EmergencyStopped, "EMERGENCY STOP: wheels stopped", -1,
         MAV_SEVERITY_EMERGENCY);
  return {};
}

SimulatedVehicle::CommandResult SimulatedVehicle::resumeFromCurrent() {
  if (m_mode == VehicleMode::Paused)
    return resume();
  if (!m_started || m_mode == VehicleMode::Finished || m_mode == VehicleMode::Idle)
    return startMission(static_cast<int>(std::exchange(m_startFrom, 0)));
  if (m_mode == VehicleMode::Driving)
    return {};
  const std::size_t next = std::min(m_pendingFirst, m_active.empty() ? 0 : m_active.size() - 1);
  if (const auto error = beginReference(next))
    return {MAV_RESULT_DENIED, "Continue denied: " + *error};
  m_tracking = atRest();
  m_pendingFirst = next;
  m_armed = true;
  m_mode = VehicleMode::Driving;
  record(VehicleEvent::Kind::Continued, "Continuing to waypoint " + std::to_string(wireSeq(next)));
  return {};
}

// The station provisions the link's key (it came over the link the operator trusts: the link
// layer cannot tell, so the simulator takes it from any station addressing it, as a vehicle on a
// USB cable would).
void SimulatedVehicle::onSigningSetup(const SetupSigning& setup) {
  if ((setup.targetSystem != 0 && setup.targetSystem != m_options.system) ||
      (setup.targetComponent != 0 && setup.targetComponent != m_options.component))
    return;
  m_signingSetup = setup;
  const bool off = turnsSigningOff(setup);
  record(VehicleEvent::Kind::MissionAccepted, off ? "Signing off: the link is unsigned"
                                                  : "Signing key set: the link is signed now");
}

// ---- outgoing ----

void SimulatedVehicle::takeReceiverOutput() {
  for (Message& m : m_receiver.takeOutbox())
    m_outbox.push_back(std::move(m));
  if (m_receiver.acceptedCount() == m_acceptedSeen)
    return;
  m_acceptedSeen = m_receiver.acceptedCount();
  const std::size_t held = m_receiver.mission().size();
  const std::size_t n = missionEncoding().homeItem && held > 0 ? held - 1 : held;  // waypoints
  // The mission being driven goes on; the new one is driven from the next start.
  if (m_mode != VehicleMode::Driving && m_mode != VehicleMode::Paused) {
    m_started = false;
    m_startFrom = 0;
    if (m_mode == VehicleMode::Finished)
      m_mode = VehicleMode::Idle;
  }
  record(VehicleEvent::Kind::MissionAccepted,
         n == 0 ? std::string("Mission cleared")
                : "Mission accepted: " + std::to_string(n) + " waypoints",
         static_cast<int>(n));
  if (n > 0 && (m_placePosition || m_placeHeading))
    placeForMission();
}

// The robot has not been started yet (a start needs a mission, and this is the first one): put it
// where the mission begins, facing along it, as if someone had carried it there. Without this a
// robot that was never told where it stands would start at the map frame's origin, often a map
// corner off the free space.
void SimulatedVehicle::placeForMission() {
  std::vector<Point2> waypoints;
  try {
    waypoints = missionPath();
  } catch (const InputError&) {
    return;  // a global mission and no datum: nothing to place on
  }
  if (waypoints.empty())
    return;
  if (m_placePosition) {
    m_pose.x = waypoints.front().x;
    m_pose.y = waypoints.front().y;
  }
  // The first waypoint the reference would drive to: closer ones are where the robot stands.
  const Point2 here{m_pose.x, m_pose.y};
  const auto ahead = std::find_if(waypoints.begin(), waypoints.end(),
                                  [&](const Point2& p) { return distance(here, p) > kStartMerge; });
  if (m_placeHeading && ahead != waypoints.end())
    m_pose.theta = std::atan2(ahead->y - here.y, ahead->x - here.x);
  m_placePosition = m_placeHeading = false;
  char text[64];
  std::snprintf(text, sizeof text, "Placed at (%.2f, %.2f) facing %.0f deg", m_pose.x, m_pose.y,
                m_pose.theta * 180.0 / M_PI);
  record(VehicleEvent::Kind::Placed, text);
}

int SimulatedVehicle::currentWaypoint() const {
  if (!m_started || m_active.empty())
    return 0;
  const std::size_t next = m_mode == VehicleMode::Driving && m_tracking ? m_progress.next()
                           : m_mode == VehicleMode::Finished            ? m_active.size()
                                                                        : m_pendingFirst;
  return static_cast<int>(std::min(next, m_active.size() - 1));
}

MissionCurrent SimulatedVehicle::missionCurrent() const {
  MissionCurrent c;
  const std::size_t held = m_receiver.mission().size();
  const std::size_t home = missionEncoding().homeItem && held > 0 ? 1 : 0;
  const std::size_t total = m_started ? m_active.size() : held - home;
  c.seq = wireSeq(static_cast<std::size_t>(currentWaypoint()));
  c.total = static_cast<std::uint16_t>(total);
  c.missionMode = m_mode == VehicleMode::Driving || m_mode == VehicleMode::Paused
                      ? kMissionModeInMission
                      : kMissionModeSuspended;
  if (total == 0)
    c.missionState = kMissionStateNoMission;
  else if (!m_started)
    c.missionState = kMissionStateNotStarted;
  else if (m_mode == VehicleMode::Driving)
    c.missionState = kMissionStateActive;
  else if (m_mode == VehicleMode::Paused)  // ArduPilot never says PAUSED (mission_state)
    c.missionState = m_options.autopilot == Autopilot::ArduPilot ? kMissionStateActive
                                                                 : kMissionStatePaused;
  else if (m_mode == VehicleMode::Finished)
    c.missionState = kMissionStateComplete;
  else
    c.missionState = kMissionStateNotStarted;  // stopped: a new start begins again
  return c;
}

// A change goes out at once and restarts the 1 Hz period.
void SimulatedVehicle::publishMissionCurrentIfChanged(Millis now) {
  const MissionCurrent current = missionCurrent();
  if (m_lastMissionCurrent && *m_lastMissionCurrent == current)
    return;
  m_lastMissionCurrent = current;
  m_outbox.push_back(current);
  m_nextMissionCurrent = now + kMissionCurrentPeriod;
}

Heartbeat SimulatedVehicle::heartbeat() const {
  Heartbeat h;
  h.type = MAV_TYPE_GROUND_ROVER;
  h.autopilot = heartbeatAutopilotOf(m_options.autopilot);
  if (m_options.autopilot != Autopilot::Generic) {
    // ArduPilot: GCS_MAVLINK_Rover::base_mode, vehicle_system_status; PX4: HEARTBEAT.hpp.
    h.baseMode = MAV_MODE_FLAG_CUSTOM_MODE_ENABLED;
    if (m_armed)
      h.baseMode |= MAV_MODE_FLAG_SAFETY_ARMED;
    if (m_options.autopilot == Autopilot::ArduPilot && m_autopilotMode == ModeKind::Auto)
      h.baseMode |= MAV_MODE_FLAG_GUIDED_ENABLED;
    if (m_autopilotMode == ModeKind::Manual)
      h.baseMode |= MAV_MODE_FLAG_MANUAL_INPUT_ENABLED;
    h.customMode = customModeFor(m_options.autopilot, m_autopilotMode).value_or(0);
    if (m_failsafe)
      h.systemStatus = MAV_STATE_CRITICAL;
    else if (m_options.autopilot == Autopilot::ArduPilot)
      h.systemStatus = m_autopilotMode == ModeKind::Hold ? MAV_STATE_STANDBY : MAV_STATE_ACTIVE;
    else
      h.systemStatus = m_armed ? MAV_STATE_ACTIVE : MAV_STATE_STANDBY;
    return h;
  }
  h.baseMode = kModeFlagCustomModeEnabled;
  if (m_armed)
    h.baseMode |= kModeFlagSafetyArmed;
  if (m_mode == VehicleMode::Driving || m_mode == VehicleMode::Paused)
    h.baseMode |= kModeFlagAutoEnabled;
  h.customMode = static_cast<std::uint32_t>(m_mode);
  h.systemStatus = m_failsafe                               ? MAV_STATE_CRITICAL
                   : m_mode == VehicleMode::EmergencyStopped ? MAV_STATE_EMERGENCY
                   : m_mode == VehicleMode::Driving          ? MAV_STATE_ACTIVE
                                                             : MAV_STATE_STANDBY;
  return h;
}

void SimulatedVehicle::sendTelemetry(Millis now) {
  const auto due = [now](Millis& next, Millis period) {
    if (now < next)
      return false;
    while (next <= now)
      next += period;
    return true;
  };
  if (due(m_nextHeartbeat, kHeartbeatPeriod))
    m_outbox.push_back(heartbeat());
  if (m_options.autopilot != Autopilot::Generic) {
    sendAutopilotTelemetry(now);
  } else if (due(m_nextPose, kPosePeriod)) {
    const auto usec = static_cast<std::uint64_t>(std::llround(simulatedTime() * 1e6));
    m_outbox.push_back(odometryOf(m_pose, m_velocity, usec));
    m_outbox.push_back(
        localPositionOf(m_pose, m_velocity, static_cast<std::uint32_t>(usec / 1000)));
  }
  if (due(m_nextMissionCurrent, kMissionCurrentPeriod)) {
    m_lastMissionCurrent = missionCurrent();
    m_outbox.push_back(*m_lastMissionCurrent);
  }
}

void SimulatedVehicle::record(VehicleEvent::Kind kind, std::string text, int seq,
                              std::uint8_t severity) {
  // Every waypoint has its MISSION_ITEM_REACHED already; a STATUSTEXT each would flood the link.
  if (kind != VehicleEvent::Kind::Reached)
    statusText(severity, text);
  m_events.push_back({kind, seq, std::move(text)});
}

void SimulatedVehicle::statusText(std::uint8_t severity, const std::string& text) {
  StatusText s;
  s.severity = severity;
  s.text = text.substr(0, kStatusTextLength);
  m_outbox.push_back(s);
}

std::vector<Message> SimulatedVehicle::takeOutbox() {
  return std::exchange(m_outbox, {});
}
std::vector<VehicleEvent> SimulatedVehicle::takeEvents() {
  return std::exchange(m_events, {});
}

}  // namespace bd::mav
