// SPDX-License-Identifier: MIT
#include "planner/link/mission_control.h"

#include <utility>

#include "planner/core/input_error.h"
#include "planner/link/mission_result_names.h"

namespace bd::mav {
namespace {

constexpr Millis kClearTimeout = 1500;
constexpr int kClearTries = 3;
constexpr std::uint8_t kMissionStateComplete = 5;  // common.xml MISSION_STATE_COMPLETE

bool isStopped(MissionState s) {
  return s == MissionState::Holding || s == MissionState::EStopped || s == MissionState::Done;
}

}  // namespace

const char* missionStateName(MissionState state) {
  switch (state) {
    case MissionState::Idle: return "Idle";
    case MissionState::Uploading: return "Uploading";
    case MissionState::Ready: return "Ready";
    case MissionState::Running: return "Running";
    case MissionState::Paused: return "Paused";
    case MissionState::Holding: return "Holding";
    case MissionState::EStopped: return "E-stopped";
    case MissionState::Done: return "Done";
    case MissionState::LinkLost: return "Link lost";
  }
  return "?";
}

MissionControl::MissionControl(ControlOptions options)
    : m_options(options),
      m_uploader(targeted(options.upload)),
      m_downloader(targeted(options.download)),
      m_commands(targeted(options.command)) {}

template <class Options>
Options MissionControl::targeted(Options options) const {
  options.targetSystem = m_system;
  options.targetComponent = m_component;
  options.ownSystem = m_options.ownSystem;
  options.ownComponent = m_options.ownComponent;
  return options;
}

// ---- inputs ----

void MissionControl::onVehicleHeartbeat(const Heartbeat& heartbeat, std::uint8_t system,
                                        std::uint8_t component, Millis) {
  m_haveVehicle = true;
  m_system = system;
  m_component = component;
  m_vehicle = vehicleStatusOf(heartbeat);
  confirmIfReached();
  followVehicle();
}

void MissionControl::handle(const Message& message, std::uint8_t fromSystem,
                            std::uint8_t fromComponent, Millis now) {
  if (m_haveVehicle && fromSystem != m_system)
    return;  // only the vehicle we talk to
  if (m_phase == Phase::Uploading)
    m_uploader.handle(message, fromSystem, fromComponent, now);
  if (m_phase == Phase::Verifying)
    m_downloader.handle(message, fromSystem, fromComponent, now);
  m_commands.handle(message, fromSystem, fromComponent, now);
  if (const auto* ack = std::get_if<MissionAck>(&message); ack && m_phase == Phase::Clearing)
    onClearAck(*ack);
  if (const auto* current = std::get_if<MissionCurrent>(&message))
    onMissionCurrent(*current);
  if (const auto* text = std::get_if<StatusText>(&message);
      text && m_action && text->severity <= MAV_SEVERITY_WARNING)
    m_vehicleTexts.push_back(text->text);
  tick(now);
}

void MissionControl::tick(Millis now) {
  if (m_phase == Phase::Uploading) {
    m_uploader.tick(now);
    if (m_uploader.status().state != UploadState::InProgress)
      onUploadDone(now);
  }
  if (m_phase == Phase::Verifying) {
    m_downloader.tick(now);
    if (!m_downloader.busy())
      onReadBack(now);
  }
  if (m_phase == Phase::Clearing && now >= m_clearDeadline) {
    if (m_clearTries >= kClearTries)
      endUpload(false, m_clearReason + "; the vehicle may still hold part of it: clear it (send a "
                                       "new mission) before driving");
    else
      startClearing(now, m_clearReason);
  }
  m_commands.tick(now);
  for (const CommandStatus& s : m_commands.takeFinished()) {
    if (!m_action || m_action->confirming ||
        s.command != m_action->plan.commands[m_action->next].command)
      continue;
    if (s.state != CommandState::Done) {
      finishAction(false, describe(s) + vehicleWords());
      continue;
    }
    ++m_action->next;
    sendNextCommand(now);
  }
  if (m_action && m_action->confirming && now >= m_action->deadline) {
    finishAction(false, "the vehicle acknowledged, but its heartbeat shows " +
                            std::string(m_vehicle.armed ? "armed" : "disarmed") + " in " +
                            m_vehicle.modeName + ", not " + m_action->plan.expected +
                            vehicleWords());
  }
}

void MissionControl::linkLost(Millis now) {
  m_linkLost = true;
  if (m_phase == Phase::Uploading)
    m_uploader.linkLost(now);
  if (m_phase == Phase::Verifying)
    m_downloader.linkLost(now);
  m_commands.linkLost(now);
  tick(now);
  if (m_phase != Phase::None)
    endUpload(false, "link lost");
  if (m_action)
    finishAction(false, "link lost");
}

void MissionControl::linkBack(Millis) {
  m_linkLost = false;
}

void MissionControl::onMissionCurrent(const MissionCurrent& current) {
  if (m_phase != Phase::None)
    return;
  // The index only goes forward (a start from waypoint 1 and a new mission set it to 0): it stays
  // the waypoint the robot was heading for when it stopped, which braking may still pass, while
  // ArduPilot resets its mission on a disarm outside AUTO (AP_Arming_Rover::disarm) and reports
  // item 0 or 1 from then on.
  m_currentIndex = std::max(m_currentIndex, pathIndexOfSeq(current.seq, m_encoding));
  if (current.total > 0)
    m_pathLength = current.total;
  if (current.missionState == kMissionStateComplete && m_started && !m_action)
    m_state = MissionState::Done;
}

// The vehicle changed by itself (a failsafe, its own mission end, another station): follow it.
void MissionControl::followVehicle() {
  if (m_action || m_phase != Phase::None)
    return;
  if (m_state == MissionState::Running &&
      (!m_vehicle.armed || m_vehicle.mode == ModeKind::Hold))
    m_state = MissionState::Holding;
  else if (m_state == MissionState::Paused && !m_vehicle.armed)
    m_state = MissionState::Holding;
}

// ---- the upload ----

void MissionControl::upload(std::vector<MissionItemInt> items, const MissionEncoding& encoding,
                            Millis now) {
  if (m_linkLost)
    return refuse(Action::Upload, "link lost");
  if (uploadBusy())
    return refuse(Action::Upload, "an upload is already in progress");
  if (m_action || m_state == MissionState::Running)
    return refuse(Action::Upload, "the robot is driving: pause or stop it first");
  m_uploader = MissionUploader(targeted(m_options.upload));
  try {
    m_uploader.start(std::move(items), now);
  } catch (const InputError& e) {
    return refuse(Action::Upload, e.what());
  }
  m_pendingEncoding = encoding;
  m_sent = m_uploader.items();
  m_phase = Phase::Uploading;
}

void MissionControl::cancelUpload(Millis now) {
  if (m_phase == Phase::Uploading) {
    m_uploader.cancel(now);
      onUploadDone(now);
  } else if (m_phase == Phase::Verifying) {
    m_downloader.cancel(now);
    endUpload(false, "cancelled");
  }
}

void MissionControl::onUploadDone(Millis now) {
  const UploadStatus& s = m_uploader.status();
  const bool complete = s.state == UploadState::Accepted || s.state == UploadState::Unconfirmed;
  if (complete && m_options.readBack) {
    m_downloader = MissionDownloader(targeted(m_options.download));
    m_downloader.start(now);
    m_phase = Phase::Verifying;
    return;
  }
  if (s.state == UploadState::Accepted)
    return endUpload(true, describe(s));
  // ArduPilot truncated its mission on MISSION_COUNT and stored every item it got: it now holds
  // part of this mission (MissionItemProtocol_Waypoints::truncate, replace_item).
  // It truncates as soon as MISSION_COUNT arrives, so anything but an unanswered COUNT, NO_SPACE
  // (checked first) or DENIED (another station's transfer) left it changed.
  const bool refusedCount =
      s.error == UploadError::HandshakeTimeout ||
      (s.error == UploadError::Rejected &&
       (s.result == MAV_MISSION_NO_SPACE || s.result == MAV_MISSION_DENIED) && s.acknowledged == 0);
  const bool partial = m_vehicle.autopilot == Autopilot::ArduPilot && !refusedCount;
  const std::string why = describe(s) + (s.error == UploadError::Rejected &&
                                                 s.result == MAV_MISSION_NO_SPACE
                                             ? " (the vehicle has no room for " +
                                                   std::to_string(s.total) + " items)"
                                             : "");
  if (partial)
    return startClearing(now, why);
  endUpload(false, why);
}

void MissionControl::onReadBack(Millis now) {
  const DownloadStatus& d = m_downloader.status();
  const bool accepted = m_uploader.status().state == UploadState::Accepted;
  if (d.state != DownloadState::Accepted) {
    if (accepted)
      return endUpload(true, describe(m_uploader.status()) + " (the read-back failed: " +
                                 describe(d) + ")");
    return endUpload(false, describe(m_uploader.status()) + "; the read-back failed: " +
                                describe(d));
  }
  const std::string difference = firstDifference(m_sent, m_downloader.items(), m_pendingEncoding);
  if (difference.empty())
    return endUpload(true, "accepted by the vehicle and read back exact: " +
                               std::to_string(decodeMissionPath(m_sent, m_pendingEncoding).size()) +
                               " waypoints");
  const std::string why = "the vehicle holds a different mission than was sent: " + difference;
  if (m_vehicle.autopilot == Autopilot::ArduPilot)
    return startClearing(now, why);
  endUpload(false, why);
}

void MissionControl::startClearing(Millis now, std::string why) {
  if (m_phase != Phase::Clearing)
    m_clearTries = 0;
  m_phase = Phase::Clearing;
  m_clearReason = std::move(why);
  ++m_clearTries;
  m_clearDeadline = now + kClearTimeout;
  MissionClearAll clear;
  clear.targetSystem = m_system;
  clear.targetComponent = m_component;
  m_outbox.emplace_back(clear);
}

void MissionControl::onClearAck(const MissionAck& ack) {
  if (ack.missionType != MAV_MISSION_TYPE_MISSION)
    return;
  if (ack.type == MAV_MISSION_ACCEPTED) {
    m_state = MissionState::Idle;
    m_started = false;
    m_pathLength = 0;
    m_currentIndex = -1;
    return endUpload(false, m_clearReason + "; the vehicle's partial mission was cleared");
  }
  endUpload(false, m_clearReason + "; clearing the partial mission failed: " +
                       missionResultName(ack.type));
}

void MissionControl::endUpload(bool ok, std::string message) {
  m_phase = Phase::None;
  if (ok) {
    m_encoding = m_pendingEncoding;
    m_state = MissionState::Ready;
    m_started = false;
    m_pathLength = static_cast<int>(decodeMissionPath(m_sent, m_encoding).size());
    m_currentIndex = 0;
  }
  m_results.push_back({Action::Upload, ok, std::move(message)});
}

// ---- the actions ----

MissionControl::StartCheck MissionControl::startCheck() const {
  if (m_linkLost || !m_haveVehicle || uploadBusy() || m_action || m_pathLength == 0)
    return StartCheck::Refused;
  if (m_state == MissionState::Ready)
    return StartCheck::Ok;
  if (m_started && isStopped(m_state))
    return StartCheck::NeedsChoice;
  return StartCheck::Refused;
}

std::string MissionControl::startQuestion() const {
  const std::string n = std::to_string(m_pathLength);
  if (m_state == MissionState::Done)
    return "The mission is done. Re-plan from where the robot stands, or drive the same mission "
           "again from waypoint 1?";
  const std::string k = std::to_string(m_currentIndex + 1);
  return std::string(m_state == MissionState::EStopped ? "Emergency-stopped" : "Stopped") +
         " before waypoint " + k + " of " + n + ". Resume from waypoint " + k +
         ", re-plan from where the robot stands, or drive the mission again from waypoint 1?";
}

void MissionControl::start(Millis now) {
  switch (startCheck()) {
    case StartCheck::Ok:
      return beginAction(Action::Start, MissionState::Running, now);
    case StartCheck::NeedsChoice:
      return refuse(Action::Start, startQuestion());
    case StartCheck::Refused:
      break;
  }
  refuse(Action::Start, m_linkLost          ? "link lost"
                        : !m_haveVehicle    ? "no vehicle"
                        : uploadBusy()      ? "an upload is in progress"
                        : m_action          ? "another command is in progress"
                        : m_pathLength == 0 ? "no mission on the vehicle: send one first"
                                            : std::string("the mission is ") +
                                                  missionStateName(m_state));
}

void MissionControl::restart(Millis now) {
  if (startCheck() == StartCheck::Refused)
    return start(now);  // says why
  beginAction(Action::Start, MissionState::Running, now);
}

void MissionControl::resume(Millis now) {
  if (startCheck() != StartCheck::NeedsChoice || m_state == MissionState::Done)
    return refuse(Action::Resume, "nothing to resume: the mission is " +
                                      std::string(missionStateName(state())));
  beginAction(Action::Resume, MissionState::Running, now, std::max(0, m_currentIndex));
}

void MissionControl::pause(Millis now) {
  if (m_state != MissionState::Running || m_action)
    return refuse(Action::Pause, std::string("the mission is ") + missionStateName(state()));
  beginAction(Action::Pause, MissionState::Paused, now);
}

void MissionControl::proceed(Millis now) {
  if (m_state != MissionState::Paused || m_action)
    return refuse(Action::Continue, std::string("the mission is ") + missionStateName(state()));
  beginAction(Action::Continue, MissionState::Running, now, std::max(0, m_currentIndex));
}

void MissionControl::stop(Millis now) {
  if (!m_haveVehicle || m_linkLost)
    return refuse(Action::Stop, m_linkLost ? "link lost" : "no vehicle");
  if (m_action && m_action->action != Action::EmergencyStop)
    finishAction(false, "replaced by stop");
  beginAction(Action::Stop, MissionState::Holding, now);
}

void MissionControl::emergencyStop(Millis now) {
  if (m_action)
    finishAction(false, "replaced by the emergency stop");
  beginAction(Action::EmergencyStop, MissionState::EStopped, now);
}

void MissionControl::beginAction(Action action, MissionState onSuccess, Millis now,
                                 int resumeIndex) {
  if (action == Action::Start)
    m_currentIndex = 0;  // from waypoint 1
  if (!m_commands.busy())
    m_commands = CommandClient(targeted(m_options.command));
  m_action = RunningAction{action, planAction(m_vehicle.autopilot, action, resumeIndex)};
  m_action->onSuccess = onSuccess;
  m_vehicleTexts.clear();
  sendNextCommand(now);
}

void MissionControl::sendNextCommand(Millis now) {
  if (m_action->next < m_action->plan.commands.size()) {
    m_commands.send(m_action->plan.commands[m_action->next], now);
    return;
  }
  m_action->confirming = true;
  m_action->deadline = now + m_options.confirmTimeout;
  confirmIfReached();
}

void MissionControl::confirmIfReached() {
  if (m_action && m_action->confirming && reached(m_action->plan, m_vehicle))
    finishAction(true, std::string(actionName(m_action->action)) + ": the vehicle is " +
                           m_action->plan.expected);
}

void MissionControl::finishAction(bool ok, std::string message) {
  const RunningAction done = *m_action;
  m_action.reset();
  if (ok) {
    m_state = done.onSuccess;
    if (done.action == Action::Start || done.action == Action::Resume)
      m_started = true;
  }
  m_results.push_back({done.action, ok, std::move(message)});
}

void MissionControl::refuse(Action action, std::string why) {
  m_results.push_back({action, false, std::move(why)});
}

std::string MissionControl::vehicleWords() const {
  if (m_vehicleTexts.empty())
    return {};
  std::string words;
  for (const std::string& t : m_vehicleTexts)
    words += (words.empty() ? "" : "; ") + t;
  return " (the vehicle says: " + words + ")";
}

// ---- outputs ----

std::vector<Message> MissionControl::takeOutbox() {
  std::vector<Message> out = std::exchange(m_outbox, {});
  for (Message& m : m_uploader.takeOutbox())
    out.push_back(std::move(m));
  for (Message& m : m_downloader.takeOutbox())
    out.push_back(std::move(m));
  for (Message& m : m_commands.takeOutbox())
    out.push_back(std::move(m));
  return out;
}

std::vector<ActionResult> MissionControl::takeResults() {
  return std::exchange(m_results, {});
}

MissionState MissionControl::state() const {
  if (m_linkLost)
    return MissionState::LinkLost;
  if (uploadBusy())
    return MissionState::Uploading;
  return m_state;
}

}  // namespace bd::mav
