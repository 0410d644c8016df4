// SPDX-License-Identifier: MIT
// The workstation's side of the robot link (LinkApi, transport/link_api.h): a transport, the
// MAVLink codec and the station's mission control (planner/link/mission_control.h: the upload with
// its read-back, the actions as the vehicle's autopilot needs them, the mission state), driven by a
// monotonic clock and a 10 ms tick; value-typed signals. It picks the vehicle (the first HEARTBEAT
// of an autopilot: a gimbal, a camera, a companion computer or another station is not one), asks
// ArduPilot and PX4 for their position at 10 Hz, and turns the telemetry into map-frame poses
// (GLOBAL_POSITION_INT and ATTITUDE through the map's datum; ODOMETRY or LOCAL_POSITION_NED from a
// generic vehicle).
#pragma once

#include <QObject>
#include <QString>
#include <memory>
#include <optional>
#include <vector>

#include "transport/link_api.h"

namespace bd::mav {
struct UploadOptions;
struct CommandOptions;
struct ControlOptions;
}  // namespace bd::mav

namespace bd {

class LinkSession : public LinkApi {  // lives in a worker QThread in the GUI
  Q_OBJECT
 public:
  explicit LinkSession(QObject* parent = nullptr);
  ~LinkSession() override;

  // For the next upload (timeouts, retries) and the next actions; call before sendMission.
  void setUploadOptions(const mav::UploadOptions& options);
  void setCommandOptions(const mav::CommandOptions& options);
  void setControlOptions(const mav::ControlOptions& options);
  // SETUP_SIGNING: sends the key to the vehicle heard from, in clear text (only over a link the
  // user trusts, a USB cable), then signs with it and accepts only frames it signed, at once.
  // False when no vehicle is online.
  bool provisionSigning(const mav::SigningKey& key, const QString& clockFile = {});
  bool signing() const;

  // Read from the session's own thread only (the CLI and tests); the GUI uses RobotLink's.
  LinkState state() const override;
  LinkStats stats() const override;
  bool uploadBusy() const override;
  mav::MissionState missionState() const override;
  VehicleInfo vehicle() const override;

 public slots:  // all callable across threads (queued); LinkApi says what each does
  // Call from the session's thread (RobotLink posts it there).
  void setSigning(const std::optional<mav::SigningKey>& key, const QString& clockFile = {}) override;
  void connectLink(const bd::LinkConfig& config) override;
  void disconnectLink() override;
  void sendPath(const bd::PathUpload& path) override;
  void setDatum(const std::optional<bd::GeoDatum>& datum) override;
  void sendMission(const std::vector<bd::mav::MissionItemInt>& items) override;
  void cancelUpload() override;
  void startMission() override;
  void restartMission() override;
  void resumeMission() override;
  void pauseMission() override;
  void continueMission() override;
  void stopMission() override;
  void emergencyStop() override;

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace bd
