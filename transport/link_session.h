// SPDX-License-Identifier: MIT
// The workstation's side of the robot link: a transport, the MAVLink codec and the mission and
// command state machines, driven by a monotonic clock and a 10 ms tick; value-typed signals.
#pragma once

#include <QMetaType>
#include <QObject>
#include <QString>
#include <memory>
#include <vector>

#include "planner/link/messages.h"
#include "transport/link_config.h"

namespace bd::mav {
struct UploadOptions;
struct CommandOptions;
}  // namespace bd::mav

namespace bd {

struct LinkStats {
  qint64 bytesIn = 0, bytesOut = 0;
  quint64 frames = 0, framesLost = 0, badCrc = 0;
  double heartbeatAge = -1;  // s since the vehicle's last heartbeat, -1 none yet
};

// Disconnected: no transport. Connecting: opening it. WaitingForVehicle: open, no vehicle
// heartbeat in the last 3 s. Online: a vehicle heartbeat within 3 s. Lost: the transport lost its
// device or connection (serial and TCP reconnect by themselves and go back to WaitingForVehicle).
enum class LinkState { Disconnected, Connecting, WaitingForVehicle, Online, Lost };
const char* linkStateName(LinkState state);  // "Disconnected", ..., "Lost"

class LinkSession : public QObject {  // lives in a worker QThread in the GUI
  Q_OBJECT
 public:
  explicit LinkSession(QObject* parent = nullptr);
  ~LinkSession() override;

  // For the next upload (timeouts, retries, target ids); call before sendMission.
  void setUploadOptions(const mav::UploadOptions& options);
  void setCommandOptions(const mav::CommandOptions& options);

  // Read from the session's own thread only (the CLI and tests); the GUI uses the signals.
  LinkState state() const;
  LinkStats stats() const;
  bool uploadBusy() const;

 public slots:  // all callable across threads (queued)
  void connectLink(const bd::LinkConfig& config);
  void disconnectLink();
  // Uploads the mission; uploadProgress while it goes, uploadFinished once at the end.
  void sendMission(const std::vector<bd::mav::MissionItemInt>& items);
  void cancelUpload();
  // Robot commands (PROTOCOL.md, "Commands"); commandFinished once for each.
  void startMission();
  void pauseMission();
  void continueMission();
  void stopMission();
  void emergencyStop();

 signals:
  void stateChanged(bd::LinkState state, const QString& detail);
  void statsChanged(const bd::LinkStats& stats);  // about 4 Hz while connected
  void uploadProgress(int acknowledged, int total);
  void uploadFinished(bool ok, const QString& message);  // message: describe(status)
  // command: MAV_CMD; result: MAV_RESULT, or -1 when no COMMAND_ACK came within the retries.
  void commandFinished(int command, int result, const QString& message);
  void poseReceived(double x, double y, double theta);  // map frame, metres, rad
  void missionCurrentChanged(int seq, int total);
  void itemReached(int seq);
  void statusText(int severity, const QString& text);
  // "-> MISSION_COUNT count=12", "<- MISSION_ACK ACCEPTED"; periodic telemetry is summarised.
  void logLine(const QString& line);

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

// Registers the types above for queued connections (the constructor calls it; idempotent).
void registerLinkMetaTypes();

}  // namespace bd

Q_DECLARE_METATYPE(bd::LinkState)
Q_DECLARE_METATYPE(bd::LinkStats)
Q_DECLARE_METATYPE(std::vector<bd::mav::MissionItemInt>)
