// SPDX-License-Identifier: MIT
// LinkSession's inside (private to transport/): bytes from the transport go through the frame
// decoder into mission control and the telemetry signals (link_session_receive.cpp); a 10 ms tick
// drives their timeouts, the 1 Hz heartbeat, the 3 s vehicle watchdog, and sends what they queued
// (link_session_impl.cpp); LinkSession's calls (link_session.cpp) reach it through `act` and
// `upload`.
#pragma once

#include <QElapsedTimer>
#include <QHostAddress>
#include <QMap>
#include <QSet>
#include <QTimer>
#include <map>
#include <memory>
#include <optional>
#include <span>

#include "planner/link/autopilot.h"
#include "planner/link/frame_codec.h"
#include "planner/link/mission_control.h"
#include "planner/link/mission_items.h"
#include "transport/link_session.h"
#include "transport/transport.h"
#include "transport/udp_transport.h"

namespace bd {

struct LinkSession::Impl {
  using Millis = mav::Millis;

  static constexpr int kTickMs = 10;
  static constexpr int kStatsMs = 250;
  static constexpr Millis kHeartbeatPeriod = 1000;
  static constexpr Millis kVehicleTimeout = 3000;  // no heartbeat this long: WaitingForVehicle
  // LOCAL_POSITION_NED only when no ODOMETRY this long.
  static constexpr Millis kOdometryPreferred = 1000;
  static constexpr Millis kTelemetrySummaryPeriod = 10000;
  static constexpr std::uint8_t kOwnSystem = 255;
  static constexpr std::uint8_t kOwnComponent = 190;  // MAV_COMP_ID_MISSIONPLANNER
  static constexpr std::uint8_t kOwnLinkId = 0;  // the signature's link id: this station's one link
  // A UDP listener decodes each sender apart until one is the vehicle; beyond this many senders
  // before that, new ones are not decoded (a flood of source addresses costs no memory).
  static constexpr std::size_t kMaxUnboundSenders = 32;

  explicit Impl(LinkSession* q) : q(q) {}

  // ---- the session's state, what goes out, its results (link_session_impl.cpp) -------------
  Millis now() const { return clock.elapsed(); }
  void setState(LinkState next, const QString& detail);
  // Open, and with a peer: UDP as the listener can only answer once the vehicle has spoken.
  bool canSend() const { return transport && transport->canWrite(); }
  void send(const mav::Message& message);
  void logMessage(const QString& arrow, const mav::Message& message, QMap<QString, int>& counts);
  void summariseTelemetry(Millis t);
  void afterEvent();
  void report(const mav::ActionResult& r);
  mav::FrameDecoder newDecoder() const;
  void applySigning();
  void onTick();
  LinkStats stats() const;
  void onTransportState(Transport::State transportState);
  bool ready(mav::Action action);  // an action needs a link; says why not
  template <class Call>
  void act(mav::Action action, Call call) {
    if (!ready(action))
      return;
    call(control, now());
    afterEvent();
  }
  void upload(const std::vector<mav::MissionItemInt>& items, const mav::MissionEncoding& encoding);

  // ---- what the vehicle sends (link_session_receive.cpp) -----------------------------------
  static std::span<const std::uint8_t> spanOf(const QByteArray& bytes);
  void onBytes(const QByteArray& bytes);
  void onDatagram(const QByteArray& bytes, const QHostAddress& address, quint16 port);
  void handleFrames(const std::vector<mav::Frame>& frames);
  void ignoreOnce(const mav::Frame& frame, const QString& why);
  void onHeartbeat(const mav::Heartbeat& m, const mav::Frame& frame, Millis t);
  void requestPositionRates();
  void showVehicle(const mav::Heartbeat& m);
  void emitPose(Point2 p, double theta);
  void onMessage(const mav::Odometry& m, const mav::Frame&, Millis t);
  void onMessage(const mav::LocalPositionNed& m, const mav::Frame&, Millis t);
  void onMessage(const mav::GlobalPositionInt& m, const mav::Frame&, Millis);
  void onMessage(const mav::Attitude& m, const mav::Frame&, Millis);
  void onMessage(const mav::MissionCurrent& m, const mav::Frame&, Millis);
  void onMessage(const mav::MissionItemReached& m, const mav::Frame&, Millis);
  void onMessage(const mav::StatusText& m, const mav::Frame&, Millis);
  template <typename Other>
  void onMessage(const Other&, const mav::Frame&, Millis) {}

  // ---- the state ----------------------------------------------------------------------------
  LinkSession* q;
  LinkConfig config;
  std::unique_ptr<Transport> transport;
  LinkState state = LinkState::Disconnected;
  QElapsedTimer clock;
  QTimer* tickTimer = nullptr;
  QTimer* statsTimer = nullptr;

  mav::FrameEncoder encoder{kOwnSystem, kOwnComponent};
  mav::FrameDecoder decoder;  // serial, TCP
  // UDP listening: the transport binds nobody by itself (PeerBinding::Manual); each sender's
  // datagrams go through a decoder of their own until one sends the vehicle's HEARTBEAT (verified,
  // with a key), whose address the transport is then bound to; the others are then dropped.
  UdpTransport* udpListener = nullptr;
  std::map<QString, mav::FrameDecoder> senderDecoders;  // key: "address:port"
  bool vehicleAdopted = false;  // set by onHeartbeat when it takes a vehicle

  // Signing (setSigning): the key, the clock's state file, and the clock the encoder and the
  // decoders share (rebuilt at connectLink after a setSigning).
  std::optional<mav::SigningKey> signingKey;
  QString signingClockFile;
  std::unique_ptr<mav::SigningClock> signingClock;
  bool signingChanged = false;
  mav::ControlOptions controlOptions;
  mav::MissionControl control;
  int lastAcknowledged = -1;
  int shownMissionState = -1;
  VehicleInfo shownVehicle;

  // The vehicle, from its heartbeats.
  std::uint8_t vehicleSystem = 0, vehicleComponent = 0;
  mav::Autopilot autopilot = mav::Autopilot::Generic;
  Millis lastHeartbeat = -1;
  Millis nextHeartbeat = 0;
  Millis lastOdometry = -kOdometryPreferred;
  double lastTheta = 0.0;
  int missionSeq = -1, missionTotal = -1;
  bool intervalsRequested = false;
  QSet<QString> ignoredSenders;  // said once each in the log
  // The map's place on the Earth, for GLOBAL_POSITION_INT (set with the path sent).
  std::optional<LocalTangentPlane> plane;
  bool saidNoDatum = false;

  // Periodic telemetry, summarised in the log.
  QMap<QString, int> telemetryIn, telemetryOut;
  Millis nextSummary = kTelemetrySummaryPeriod;
  QString lastTransportError;
};

}  // namespace bd
