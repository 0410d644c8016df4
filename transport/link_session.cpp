// SPDX-License-Identifier: MIT
// LinkSession: bytes from the transport go through the frame decoder into the uploader, the command
// client and the telemetry signals; a 10 ms tick drives their timeouts, the 1 Hz heartbeat, the
// 3 s vehicle watchdog, and sends what they queued.
#include "transport/link_session.h"

#include <QElapsedTimer>
#include <QMap>
#include <QTimer>
#include <cmath>
#include <span>

#include "planner/link/command_client.h"
#include "planner/link/frame_codec.h"
#include "planner/link/mission_items.h"
#include "planner/link/mission_uploader.h"
#include "transport/message_log.h"
#include "transport/transport.h"
#include "transport/udp_transport.h"

namespace bd {
namespace {

using mav::Millis;

constexpr int kTickMs = 10;
constexpr int kStatsMs = 250;
constexpr Millis kHeartbeatPeriod = 1000;
constexpr Millis kVehicleTimeout = 3000;     // no heartbeat this long: WaitingForVehicle
constexpr Millis kOdometryPreferred = 1000;  // LOCAL_POSITION_NED only when no ODOMETRY this long
constexpr Millis kTelemetrySummaryPeriod = 10000;
constexpr std::uint8_t kOwnSystem = 255;
constexpr std::uint8_t kOwnComponent = 190;  // MAV_COMP_ID_MISSIONPLANNER

// ODOMETRY's quaternion (w, x, y, z; body to NED) -> yaw about down.
double yawOf(const std::array<float, 4>& q) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  return std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
}

}  // namespace

const char* linkStateName(LinkState state) {
  switch (state) {
    case LinkState::Disconnected:
      return "Disconnected";
    case LinkState::Connecting:
      return "Connecting";
    case LinkState::WaitingForVehicle:
      return "WaitingForVehicle";
    case LinkState::Online:
      return "Online";
    case LinkState::Lost:
      return "Lost";
  }
  return "?";
}

void registerLinkMetaTypes() {
  qRegisterMetaType<bd::LinkConfig>("bd::LinkConfig");
  qRegisterMetaType<bd::LinkState>("bd::LinkState");
  qRegisterMetaType<bd::LinkStats>("bd::LinkStats");
  qRegisterMetaType<std::vector<bd::mav::MissionItemInt>>("std::vector<bd::mav::MissionItemInt>");
}

struct LinkSession::Impl {
  explicit Impl(LinkSession* q) : q(q) {}

  LinkSession* q;
  LinkConfig config;
  std::unique_ptr<Transport> transport;
  LinkState state = LinkState::Disconnected;
  QElapsedTimer clock;
  QTimer* tickTimer = nullptr;
  QTimer* statsTimer = nullptr;

  mav::FrameEncoder encoder{kOwnSystem, kOwnComponent};
  mav::FrameDecoder decoder;
  mav::UploadOptions uploadOptions;
  mav::CommandOptions commandOptions;
  mav::MissionUploader uploader;
  mav::CommandClient commands;
  bool uploadReported = true;  // uploadFinished emitted for the current upload
  int lastAcknowledged = -1;

  // The vehicle, from its heartbeats.
  std::uint8_t vehicleSystem = 0, vehicleComponent = 0;
  Millis lastHeartbeat = -1;
  Millis nextHeartbeat = 0;
  Millis lastOdometry = -kOdometryPreferred;
  double lastTheta = 0.0;
  int missionSeq = -1, missionTotal = -1;

  // Periodic telemetry, summarised in the log.
  QMap<QString, int> telemetryIn, telemetryOut;
  Millis nextSummary = kTelemetrySummaryPeriod;

  Millis now() const { return clock.elapsed(); }

  void setState(LinkState next, const QString& detail) {
    if (next == state)
      return;
    state = next;
    emit q->logLine(QStringLiteral("link %1%2")
                        .arg(QLatin1String(linkStateName(next)),
                             detail.isEmpty() ? QString() : QStringLiteral(": ") + detail));
    emit q->stateChanged(next, detail);
  }

  // Open, and with a peer: UDP as the listener can only answer once the vehicle has spoken.
  bool canSend() const { return transport && transport->canWrite(); }

  void send(const mav::Message& message) {
    if (!canSend())
      return;
    std::vector<std::uint8_t> frame;
    encoder.encode(message, frame);
    transport->write(QByteArray(reinterpret_cast<const char*>(frame.data()),
                                static_cast<qsizetype>(frame.size())));
    logMessage(QStringLiteral("->"), message, telemetryOut);
  }

  void logMessage(const QString& arrow, const mav::Message& message, QMap<QString, int>& counts) {
    if (isPeriodicTelemetry(message)) {
      ++counts[QLatin1String(mav::messageName(message))];
      return;
    }
    emit q->logLine(arrow + QLatin1Char(' ') + describeMessage(message));
  }

  void summariseTelemetry(Millis t) {
    if (t < nextSummary)
      return;
    nextSummary = t + kTelemetrySummaryPeriod;
    auto list = [](const QMap<QString, int>& counts) {
      QStringList parts;
      for (auto it = counts.begin(); it != counts.end(); ++it)
        parts << QStringLiteral("%1 %2").arg(it.value()).arg(it.key());
      return parts.join(QStringLiteral(", "));
    };
    if (!telemetryIn.isEmpty() || !telemetryOut.isEmpty()) {
      emit q->logLine(
          QStringLiteral("telemetry in the last %1 s: <- %2; -> %3")
              .arg(kTelemetrySummaryPeriod / 1000)
              .arg(telemetryIn.isEmpty() ? QStringLiteral("none") : list(telemetryIn),
                   telemetryOut.isEmpty() ? QStringLiteral("none") : list(telemetryOut)));
    }
    telemetryIn.clear();
    telemetryOut.clear();
  }

  void flushOutboxes() {
    for (const mav::Message& m : uploader.takeOutbox())
      send(m);
    for (const mav::Message& m : commands.takeOutbox())
      send(m);
  }

  void reportUpload() {
    const mav::UploadStatus& s = uploader.status();
    if (uploadReported)
      return;
    if (s.acknowledged != lastAcknowledged) {
      lastAcknowledged = s.acknowledged;
      emit q->uploadProgress(s.acknowledged, s.total);
    }
    if (s.state == mav::UploadState::Accepted || s.state == mav::UploadState::Failed) {
      uploadReported = true;
      const QString message = QString::fromStdString(mav::describe(s));
      emit q->logLine(QStringLiteral("upload %1").arg(message));
      emit q->uploadFinished(s.state == mav::UploadState::Accepted, message);
    }
  }

  void reportCommands() {
    for (const mav::CommandStatus& s : commands.takeFinished()) {
      const bool answered =
          s.state == mav::CommandState::Done || s.error == mav::CommandError::Rejected;
      emit q->commandFinished(s.command, answered ? s.result : -1,
                              QString::fromStdString(mav::describe(s)));
    }
  }

  void afterEvent() {
    flushOutboxes();
    reportUpload();
    reportCommands();
  }

  void onBytes(const QByteArray& bytes) {
    const auto* data = reinterpret_cast<const std::uint8_t*>(bytes.constData());
    const Millis t = now();
    for (const mav::Frame& frame : decoder.push(std::span(data, bytes.size()))) {
      const std::optional<mav::Message> message = mav::decodeMessage(frame);
      if (!message)
        continue;
      logMessage(QStringLiteral("<-"), *message, telemetryIn);
      uploader.handle(*message, frame.sysid, frame.compid, t);
      commands.handle(*message, frame.sysid, frame.compid, t);
      std::visit([&](const auto& m) { onMessage(m, frame, t); }, *message);
    }
    afterEvent();
  }

  void onMessage(const mav::Heartbeat& m, const mav::Frame& frame, Millis t) {
    if (m.type == mav::MAV_TYPE_GCS)
      return;  // another ground station on the link, not the vehicle
    vehicleSystem = frame.sysid;
    vehicleComponent = frame.compid;
    lastHeartbeat = t;
    if (state == LinkState::WaitingForVehicle)
      setState(LinkState::Online,
               QStringLiteral("vehicle %1/%2").arg(frame.sysid).arg(frame.compid));
  }
  void onMessage(const mav::Odometry& m, const mav::Frame&, Millis t) {
    if (m.frameId != mav::MAV_FRAME_LOCAL_NED)
      return;
    lastOdometry = t;
    const Pose2 pose = mav::mapFromNed(mav::NedPose{m.x, m.y, yawOf(m.q)});
    lastTheta = pose.theta;
    emit q->poseReceived(pose.x, pose.y, pose.theta);
  }
  void onMessage(const mav::LocalPositionNed& m, const mav::Frame&, Millis t) {
    if (t - lastOdometry < kOdometryPreferred)
      return;  // ODOMETRY carries the heading as well; this one only the position
    const Point2 p = mav::mapFromNed(Eigen::Vector2d(m.x, m.y));
    const double speed = std::hypot(m.vx, m.vy);
    if (speed > 0.05)
      lastTheta = mav::mapThetaFromNedYaw(std::atan2(m.vy, m.vx));
    emit q->poseReceived(p.x, p.y, lastTheta);
  }
  void onMessage(const mav::MissionCurrent& m, const mav::Frame&, Millis) {
    if (m.seq == missionSeq && m.total == missionTotal)
      return;
    missionSeq = m.seq;
    missionTotal = m.total;
    emit q->logLine(QStringLiteral("<- ") + describeMessage(m));
    emit q->missionCurrentChanged(m.seq, m.total);
  }
  void onMessage(const mav::MissionItemReached& m, const mav::Frame&, Millis) {
    emit q->itemReached(m.seq);
  }
  void onMessage(const mav::StatusText& m, const mav::Frame&, Millis) {
    emit q->statusText(m.severity, QString::fromStdString(m.text));
  }
  template <typename Other>
  void onMessage(const Other&, const mav::Frame&, Millis) {}

  void onTick() {
    const Millis t = now();
    uploader.tick(t);
    commands.tick(t);
    if (t >= nextHeartbeat) {
      nextHeartbeat = t + kHeartbeatPeriod;
      mav::Heartbeat hb;
      hb.type = mav::MAV_TYPE_GCS;
      hb.autopilot = mav::MAV_AUTOPILOT_INVALID;
      hb.systemStatus = mav::MAV_STATE_ACTIVE;
      send(hb);
    }
    if (state == LinkState::Online && t - lastHeartbeat > kVehicleTimeout)
      setState(LinkState::WaitingForVehicle,
               QStringLiteral("no vehicle heartbeat for %1 s").arg(kVehicleTimeout / 1000));
    summariseTelemetry(t);
    afterEvent();
  }

  LinkStats stats() const {
    LinkStats s;
    if (transport) {
      s.bytesIn = transport->bytesIn();
      s.bytesOut = transport->bytesOut();
    }
    const mav::DecoderStats& d = decoder.stats();
    s.frames = d.frames;
    s.framesLost = d.framesLost;
    s.badCrc = d.badCrc;
    s.heartbeatAge = lastHeartbeat < 0 ? -1.0 : (now() - lastHeartbeat) / 1000.0;
    return s;
  }

  void onTransportState(Transport::State transportState) {
    const Millis t = now();
    if (transportState == Transport::State::Lost) {
      uploader.linkLost(t);
      commands.linkLost(t);
      setState(LinkState::Lost, lastTransportError);
      afterEvent();
    } else if (transportState == Transport::State::Open && state == LinkState::Lost) {
      // The decoder resynchronises by itself; resetting it would zero the link's counters.
      // "back on serial /dev/ttyUSB0 @ 115200": the device is back, or the TCP peer accepted again.
      setState(LinkState::WaitingForVehicle,
               QStringLiteral("back on %1").arg(transport->description()));
    }
  }
  QString lastTransportError;

  // Targets the vehicle we have heard from (else the options' ids).
  template <typename Options>
  Options targeted(Options options) const {
    if (vehicleSystem != 0) {
      options.targetSystem = vehicleSystem;
      options.targetComponent = vehicleComponent;
    }
    options.ownSystem = kOwnSystem;
    options.ownComponent = kOwnComponent;
    return options;
  }

  void sendCommand(std::uint16_t command, float param1, float param2 = 0) {
    if (!transport || state == LinkState::Lost) {
      emit q->commandFinished(
          command, -1, transport ? QStringLiteral("link lost") : QStringLiteral("not connected"));
      return;
    }
    if (!commands.busy())
      commands = mav::CommandClient(targeted(commandOptions));
    mav::CommandLong c;
    c.command = command;
    c.param1 = param1;
    c.param2 = param2;
    commands.send(c, now());
    afterEvent();
  }
};

LinkSession::LinkSession(QObject* parent) : QObject(parent), m_impl(std::make_unique<Impl>(this)) {
  registerLinkMetaTypes();
  m_impl->clock.start();
  m_impl->tickTimer = new QTimer(this);
  m_impl->tickTimer->setInterval(kTickMs);
  connect(m_impl->tickTimer, &QTimer::timeout, this, [this] { m_impl->onTick(); });
  m_impl->statsTimer = new QTimer(this);
  m_impl->statsTimer->setInterval(kStatsMs);
  connect(m_impl->statsTimer, &QTimer::timeout, this,
          [this] { emit statsChanged(m_impl->stats()); });
}

LinkSession::~LinkSession() = default;

void LinkSession::setUploadOptions(const mav::UploadOptions& options) {
  m_impl->uploadOptions = options;
}

void LinkSession::setCommandOptions(const mav::CommandOptions& options) {
  m_impl->commandOptions = options;
}

LinkState LinkSession::state() const {
  return m_impl->state;
}
LinkStats LinkSession::stats() const {
  return m_impl->stats();
}
bool LinkSession::uploadBusy() const {
  return m_impl->uploader.busy();
}

void LinkSession::connectLink(const LinkConfig& config) {
  disconnectLink();
  Impl& d = *m_impl;
  d.config = config;
  d.decoder.reset();
  d.lastHeartbeat = -1;
  d.vehicleSystem = d.vehicleComponent = 0;
  d.missionSeq = d.missionTotal = -1;
  d.setState(LinkState::Connecting, describe(config));
  d.transport = makeTransport(config);
  Transport* t = d.transport.get();
  connect(t, &Transport::bytesReceived, this, [this](const QByteArray& b) { m_impl->onBytes(b); });
  connect(t, &Transport::errorOccurred, this,
          [this](const QString& message) { m_impl->lastTransportError = message; });
  connect(t, &Transport::stateChanged, this,
          [this](Transport::State s) { m_impl->onTransportState(s); });
  // A second vehicle (or anyone) sending to our UDP port is dropped; the log says so once.
  if (auto* udp = qobject_cast<UdpTransport*>(t))
    connect(udp, &UdpTransport::senderIgnored, this, &LinkSession::logLine);
  if (!t->open()) {
    const QString why = d.lastTransportError;
    d.transport.release()->deleteLater();
    d.setState(LinkState::Disconnected, why);
    return;
  }
  d.nextHeartbeat = d.now();
  d.setState(LinkState::WaitingForVehicle, t->description());
  d.tickTimer->start();
  d.statsTimer->start();
}

void LinkSession::disconnectLink() {
  Impl& d = *m_impl;
  if (!d.transport)
    return;
  if (d.uploader.busy()) {
    d.uploader.cancel(d.now());
    d.afterEvent();
  }
  d.commands.linkLost(d.now());
  d.reportCommands();
  d.tickTimer->stop();
  d.statsTimer->stop();
  emit statsChanged(d.stats());
  // Deleted later: this may run inside one of the transport's own signals.
  d.transport->disconnect(this);
  d.transport->close();
  d.transport.release()->deleteLater();
  d.setState(LinkState::Disconnected, QString());
}

void LinkSession::sendMission(const std::vector<mav::MissionItemInt>& items) {
  Impl& d = *m_impl;
  QString refusal;
  if (!d.transport)
    refusal = QStringLiteral("not connected");
  else if (d.state == LinkState::Lost)
    refusal = QStringLiteral("link lost");
  else if (d.uploader.busy())
    refusal = QStringLiteral("an upload is already in progress");
  if (!refusal.isEmpty()) {
    emit uploadFinished(false, refusal);
    return;
  }
  d.uploader = mav::MissionUploader(d.targeted(d.uploadOptions));
  d.uploadReported = false;
  d.lastAcknowledged = -1;
  emit logLine(QStringLiteral("upload of %1 items started").arg(items.size()));
  try {
    d.uploader.start(items, d.now());
  } catch (const std::exception& e) {
    d.uploadReported = true;
    emit uploadFinished(false, QString::fromUtf8(e.what()));
    return;
  }
  d.afterEvent();
}

void LinkSession::cancelUpload() {
  Impl& d = *m_impl;
  if (!d.uploader.busy())
    return;
  d.uploader.cancel(d.now());
  d.afterEvent();
}

void LinkSession::startMission() {
  m_impl->sendCommand(mav::MAV_CMD_MISSION_START, 0);
}
void LinkSession::pauseMission() {
  m_impl->sendCommand(mav::MAV_CMD_DO_PAUSE_CONTINUE, 0);
}
void LinkSession::continueMission() {
  m_impl->sendCommand(mav::MAV_CMD_DO_PAUSE_CONTINUE, 1);
}
void LinkSession::stopMission() {
  m_impl->sendCommand(mav::MAV_CMD_COMPONENT_ARM_DISARM, 0);
}
void LinkSession::emergencyStop() {
  m_impl->sendCommand(mav::MAV_CMD_COMPONENT_ARM_DISARM, 0, mav::kForceDisarmMagic);
}

}  // namespace bd
