// SPDX-License-Identifier: MIT
// The workstation's side of the robot link: a transport, the MAVLink codec and the station's
// mission control (planner/link/mission_control.h: the upload with its read-back, the actions as
// the vehicle's autopilot needs them, the mission state), driven by a monotonic clock and a 10 ms
// tick; value-typed signals. It picks the vehicle (the first HEARTBEAT of an autopilot: a gimbal,
// a camera, a companion computer or another station is not one), asks ArduPilot and PX4 for their
// position at 10 Hz, and turns the telemetry into map-frame poses (GLOBAL_POSITION_INT and
// ATTITUDE through the map's datum; ODOMETRY or LOCAL_POSITION_NED from a generic vehicle).
#pragma once

#include <QMetaType>
#include <QObject>
#include <QString>
#include <memory>
#include <optional>
#include <vector>

#include "planner/core/geo_datum.h"
#include "planner/core/geometry.h"
#include "planner/link/messages.h"
#include "planner/link/mission_items.h"
#include "planner/link/signing.h"
#include "transport/link_config.h"

namespace bd::mav {
struct UploadOptions;
struct CommandOptions;
struct ControlOptions;
}  // namespace bd::mav

namespace bd {

struct LinkStats {
  qint64 bytesIn = 0, bytesOut = 0;
  quint64 frames = 0, framesLost = 0, badCrc = 0;
  double heartbeatAge = -1;  // s since the vehicle's last heartbeat, -1 none yet
  // Frames the signing policy dropped (DecoderStats, planner/link/frame_codec.h), from every
  // sender heard: without a key, signed ones; with one, unsigned ones (RADIO_STATUS excepted),
  // those signed with another key, replays and new streams a minute behind.
  quint64 signedDropped = 0, unsignedDropped = 0, badSignature = 0, replayed = 0,
          staleTimestamp = 0;
  qint64 ignoredDatagrams = 0;  // UDP: datagrams from an address other than the vehicle's
  quint64 rejectedFrames() const {
    return signedDropped + unsignedDropped + badSignature + replayed + staleTimestamp;
  }
};

// Disconnected: no transport. Connecting: opening it. WaitingForVehicle: open, no vehicle
// heartbeat in the last 3 s. Online: a vehicle heartbeat within 3 s. Lost: the transport lost its
// device or connection (serial and TCP reconnect by themselves and go back to WaitingForVehicle).
enum class LinkState { Disconnected, Connecting, WaitingForVehicle, Online, Lost };
const char* linkStateName(LinkState state);  // "Disconnected", ..., "Lost"

// The vehicle as its heartbeat shows it.
struct VehicleInfo {
  QString autopilot;  // "ardupilot", "px4", "generic"; empty: no vehicle yet
  bool armed = false;
  QString mode;        // "AUTO", "HOLD", "AUTO MISSION", "Driving", ...
  bool failsafe = false;  // system_status CRITICAL: the vehicle reports a failsafe
  int system = 0, component = 0;
};

// How a path goes to the vehicle: through this datum (required by global waypoints), in the frame
// the vehicle's autopilot needs unless `frame` says otherwise (--frame).
struct PathUpload {
  std::vector<Point2> worldPath;  // map frame, metres
  std::optional<GeoDatum> datum;
  std::optional<mav::MissionFrame> frame;
  float acceptanceRadius = 0.0f;
};

class LinkSession : public QObject {  // lives in a worker QThread in the GUI
  Q_OBJECT
 public:
  explicit LinkSession(QObject* parent = nullptr);
  ~LinkSession() override;

  // For the next upload (timeouts, retries) and the next actions; call before sendMission.
  void setUploadOptions(const mav::UploadOptions& options);
  void setCommandOptions(const mav::CommandOptions& options);
  void setControlOptions(const mav::ControlOptions& options);
  // MAVLink 2 signing from the next connectLink on (PROTOCOL.md, "Security"): with a key, every
  // frame sent is signed and only frames signed with it are read (RADIO_STATUS excepted); without
  // one (the default), signed frames are dropped. `clockFile` keeps the signing timestamp across
  // restarts (signingClockFile in transport/link_signing.h; empty: in memory only); a clock file
  // that cannot be read or written makes connectLink fail (Disconnected, the reason as detail).
  // Call from the session's thread (RobotLink posts it there); the key is never logged.
  void setSigning(const std::optional<mav::SigningKey>& key, const QString& clockFile = {});
  // SETUP_SIGNING: sends the key to the vehicle heard from, in clear text (only over a link the
  // user trusts, a USB cable), then signs with it and accepts only frames it signed, at once.
  // False when no vehicle is online.
  bool provisionSigning(const mav::SigningKey& key, const QString& clockFile = {});
  bool signing() const;

  // Read from the session's own thread only (the CLI and tests); the GUI uses the signals.
  LinkState state() const;
  LinkStats stats() const;
  bool uploadBusy() const;
  int missionState() const;  // mav::MissionState
  VehicleInfo vehicle() const;

 public slots:  // all callable across threads (queued)
  void connectLink(const bd::LinkConfig& config);
  void disconnectLink();
  // Encodes the path for the vehicle heard from (missionEncodingFor its autopilot) and uploads
  // it; uploadProgress while it goes, uploadFinished once at the end (after the read-back).
  void sendPath(const bd::PathUpload& path);
  // The map's datum, for drawing GLOBAL_POSITION_INT before any path was sent (sendPath sets it
  // too).
  void setDatum(const std::optional<bd::GeoDatum>& datum);
  // Uploads items as they are, read as the local frame (the generic vehicle; tests).
  void sendMission(const std::vector<bd::mav::MissionItemInt>& items);
  void cancelUpload();
  // Robot actions (PROTOCOL.md, "Starting, pausing, stopping"); actionFinished once for each.
  // startMission after a stop, an emergency stop or the end asks (startNeedsChoice) instead of
  // driving: then resumeMission (from the current waypoint), or a new path, or restartMission.
  void startMission();
  void restartMission();
  void resumeMission();
  void pauseMission();
  void continueMission();
  void stopMission();
  void emergencyStop();

 signals:
  void stateChanged(bd::LinkState state, const QString& detail);
  void statsChanged(const bd::LinkStats& stats);  // about 4 Hz while connected
  void uploadProgress(int acknowledged, int total);
  void uploadFinished(bool ok, const QString& message);  // message: describe(status)
  // action: mav::Action; message: one line for the user (the vehicle's reason when it gave one).
  void actionFinished(int action, bool ok, const QString& message);
  void startNeedsChoice(const QString& question);
  void missionStateChanged(int state);  // mav::MissionState
  void vehicleChanged(const bd::VehicleInfo& vehicle);
  void poseReceived(double x, double y, double theta);  // map frame, metres, rad
  // The waypoint being driven to and reached, as path indices (ArduPilot's home item taken off).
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
Q_DECLARE_METATYPE(bd::VehicleInfo)
Q_DECLARE_METATYPE(bd::PathUpload)
Q_DECLARE_METATYPE(std::vector<bd::mav::MissionItemInt>)
