// SPDX-License-Identifier: MIT
// The workstation's robot link as its users see it, declared once: the values it speaks in, the
// calls (connect, upload, drive the mission) and the signals. LinkSession implements it in the
// thread it lives in (the CLI, the transport tests); RobotLink (widgets/robot/robot_link.h) is the
// GUI thread's handle on a LinkSession in a worker thread; the Robot panel talks to whichever it
// is handed, and its tests to a fake. The calls return at once; what became of them comes back as
// signals.
#pragma once

#include <QMetaType>
#include <QObject>
#include <QString>
#include <optional>
#include <vector>

#include "planner/core/geo_datum.h"
#include "planner/core/geometry.h"
#include "planner/link/messages.h"
#include "planner/link/mission_control.h"
#include "planner/link/mission_items.h"
#include "planner/link/signing.h"
#include "transport/link_config.h"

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

class LinkApi : public QObject {
  Q_OBJECT

 public:
  using QObject::QObject;

  // What the link has heard last, as the caller's thread knows it.
  virtual LinkState state() const = 0;
  virtual LinkStats stats() const = 0;
  virtual bool uploadBusy() const = 0;
  virtual mav::MissionState missionState() const = 0;  // as the link's mission control has it
  virtual VehicleInfo vehicle() const = 0;

 public slots:
  // MAVLink 2 signing from the next connectLink on (PROTOCOL.md, "Security"): with a key, every
  // frame sent is signed and only frames signed with it are read (RADIO_STATUS excepted); without
  // one (the default), signed frames are dropped. `clockFile` keeps the signing timestamp across
  // restarts (signingClockFile in transport/link_signing.h; empty: in memory only); a clock file
  // that cannot be read or written makes connectLink fail (Disconnected, the reason as detail).
  // The key is never shown or logged.
  virtual void setSigning(const std::optional<mav::SigningKey>& key,
                          const QString& clockFile = {}) = 0;
  virtual void connectLink(const bd::LinkConfig& config) = 0;
  virtual void disconnectLink() = 0;
  // Encodes the path for the vehicle heard from (missionEncodingFor its autopilot) and uploads
  // it; uploadProgress while it goes, uploadFinished once at the end (after the read-back).
  virtual void sendPath(const bd::PathUpload& path) = 0;
  // Uploads items as they are, read as the local frame (the generic vehicle; tests).
  virtual void sendMission(const std::vector<bd::mav::MissionItemInt>& items) = 0;
  // The map's datum, for drawing GLOBAL_POSITION_INT before any path was sent (sendPath sets it
  // too).
  virtual void setDatum(const std::optional<bd::GeoDatum>& datum) = 0;
  virtual void cancelUpload() = 0;
  // Robot actions (PROTOCOL.md, "Starting, pausing, stopping"); actionFinished once for each.
  // startMission after a stop, an emergency stop or the end asks (startNeedsChoice) instead of
  // driving: then resumeMission (from the current waypoint), or a new path, or restartMission.
  virtual void startMission() = 0;
  virtual void restartMission() = 0;
  virtual void resumeMission() = 0;
  virtual void pauseMission() = 0;
  virtual void continueMission() = 0;
  virtual void stopMission() = 0;
  virtual void emergencyStop() = 0;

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
};

// Registers the types above for queued connections (LinkSession's constructor calls it;
// idempotent).
void registerLinkMetaTypes();

}  // namespace bd

Q_DECLARE_METATYPE(bd::LinkState)
Q_DECLARE_METATYPE(bd::LinkStats)
Q_DECLARE_METATYPE(bd::VehicleInfo)
Q_DECLARE_METATYPE(bd::PathUpload)
Q_DECLARE_METATYPE(std::vector<bd::mav::MissionItemInt>)
