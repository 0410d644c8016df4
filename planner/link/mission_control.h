// SPDX-License-Identifier: MIT
// The station's mission control: one state a user reads (Idle, Uploading, Ready, Running, Paused,
// Holding, E-stopped, Done, Link lost), the upload with its read-back, and the start / pause /
// continue / stop / emergency stop actions as the vehicle's autopilot needs them
// (mission_actions.h), each done only when the vehicle's HEARTBEAT shows it. Plain C++: decoded
// messages in, messages out, a clock passed in (the Qt link session and the tests drive it).
//
// The upload: MissionUploader, then a MissionDownloader reads the mission back and compares it
// item for item in its integer units (mission_items.h, firstDifference). A lost final ACK
// (Unconfirmed) is settled by the same read-back. ArduPilot stores items as they arrive, so when
// an upload to it fails the vehicle is left holding part of the new mission: it is cleared
// (MISSION_CLEAR_ALL) and the failure says so.
//
// A safe restart: after a stop, an emergency stop or the end of the mission, start() is refused
// with a question (StartCheck::NeedsChoice): resume from the current waypoint (resume()), or
// re-plan from where the robot stands and upload that (a new mission, then start()), or run the
// mission again from its first waypoint (restart()). The robot never drives back to waypoint 1
// unasked.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "planner/link/autopilot.h"
#include "planner/link/command_client.h"
#include "planner/link/link_clock.h"
#include "planner/link/messages.h"
#include "planner/link/mission_actions.h"
#include "planner/link/mission_downloader.h"
#include "planner/link/mission_items.h"
#include "planner/link/mission_uploader.h"

namespace bd::mav {

enum class MissionState { Idle, Uploading, Ready, Running, Paused, Holding, EStopped, Done, LinkLost };
const char* missionStateName(MissionState state);  // "Idle", ..., "E-stopped", "Link lost"

struct ActionResult {
  Action action = Action::Upload;
  bool ok = false;
  std::string message;  // one line for the user: what happened, or why not (the vehicle's words)
};

struct ControlOptions {
  UploadOptions upload;
  DownloadOptions download;
  CommandOptions command;
  Millis confirmTimeout = 5000;  // the last command ACKed -> the HEARTBEAT shows the result
  bool readBack = true;          // download the mission after an upload and compare
  std::uint8_t ownSystem = 255, ownComponent = 190;
};

class MissionControl {
 public:
  explicit MissionControl(ControlOptions options = {});

  // Every HEARTBEAT of the vehicle the link chose (autopilotHeartbeat): its ids become the
  // targets, its status the truth the actions wait for.
  void onVehicleHeartbeat(const Heartbeat& heartbeat, std::uint8_t system, std::uint8_t component,
                          Millis now);
  void handle(const Message& message, std::uint8_t fromSystem, std::uint8_t fromComponent,
              Millis now);
  void tick(Millis now);
  void linkLost(Millis now);  // the transport or the vehicle's heartbeat is gone
  void linkBack(Millis now);

  // Items encoded with `encoding` (missionEncodingFor the vehicle's autopilot).
  void upload(std::vector<MissionItemInt> items, const MissionEncoding& encoding, Millis now);
  void cancelUpload(Millis now);

  enum class StartCheck { Ok, NeedsChoice, Refused };
  // Ok: Ready (a mission accepted and never started). NeedsChoice: stopped, e-stopped or done:
  // the user chooses resume, re-plan or restart. Refused: no mission, busy, or no link.
  StartCheck startCheck() const;
  std::string startQuestion() const;  // "Stopped before waypoint 4 of 12: resume from there, ..."
  void start(Millis now);     // only when startCheck() == Ok (else an ActionResult says why)
  void restart(Millis now);   // from the first waypoint, asked for explicitly
  void resume(Millis now);    // from the current waypoint
  void pause(Millis now);
  void proceed(Millis now);   // continue after a pause
  void stop(Millis now);
  void emergencyStop(Millis now);  // always sent at once; ends any other action

  std::vector<Message> takeOutbox();
  std::vector<ActionResult> takeResults();

  MissionState state() const;
  const VehicleStatus& vehicle() const { return m_vehicle; }
  bool hasVehicle() const { return m_haveVehicle; }
  std::uint8_t vehicleSystem() const { return m_system; }
  std::uint8_t vehicleComponent() const { return m_component; }
  const UploadStatus& uploadStatus() const { return m_uploader.status(); }
  bool uploadBusy() const { return m_phase == Phase::Uploading || m_phase == Phase::Verifying ||
                                   m_phase == Phase::Clearing; }
  bool actionBusy() const { return m_action.has_value(); }
  const MissionEncoding& encoding() const { return m_encoding; }
  // The path index of the waypoint being driven to (MISSION_CURRENT, the home item taken off),
  // -1 before any; and the path's length.
  int currentIndex() const { return m_currentIndex; }
  int pathLength() const { return m_pathLength; }

 private:
  enum class Phase { None, Uploading, Verifying, Clearing };
  struct RunningAction {
    Action action;
    ActionPlan plan;
    std::size_t next = 0;        // the next command to send
    bool confirming = false;     // every command ACKed: waiting for the HEARTBEAT
    Millis deadline = 0;
    MissionState onSuccess = MissionState::Idle;
  };

  void beginAction(Action action, MissionState onSuccess, Millis now, int resumeIndex = 0);
  void sendNextCommand(Millis now);
  void onCommandsFinished(Millis now);
  void confirmIfReached();
  void finishAction(bool ok, std::string message);
  void refuse(Action action, std::string why);
  void onUploadDone(Millis now);
  void onReadBack(Millis now);
  void startClearing(Millis now, std::string why);
  void onClearAck(const MissionAck& ack);
  void endUpload(bool ok, std::string message);
  void onMissionCurrent(const MissionCurrent& current);
  void followVehicle();
  template <class Options>
  Options targeted(Options options) const;
  std::string vehicleWords() const;

  ControlOptions m_options;
  MissionUploader m_uploader;
  MissionDownloader m_downloader;
  CommandClient m_commands;
  std::vector<Message> m_outbox;
  std::vector<ActionResult> m_results;

  bool m_haveVehicle = false;
  std::uint8_t m_system = 1, m_component = 1;
  VehicleStatus m_vehicle;
  bool m_linkLost = false;

  Phase m_phase = Phase::None;
  MissionEncoding m_encoding;         // of the mission held
  MissionEncoding m_pendingEncoding;  // of the one being uploaded
  std::vector<MissionItemInt> m_sent;
  std::string m_clearReason;
  int m_clearTries = 0;
  Millis m_clearDeadline = 0;

  MissionState m_state = MissionState::Idle;  // what the last action or event made it
  bool m_started = false;                      // the mission held has been started
  int m_currentIndex = -1, m_pathLength = 0;
  std::optional<RunningAction> m_action;
  std::vector<std::string> m_vehicleTexts;  // STATUSTEXT warnings during the running action
};

}  // namespace bd::mav
