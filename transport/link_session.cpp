// SPDX-License-Identifier: MIT
// LinkSession: bytes from the transport go through the frame decoder into the uploader, the command
// client and the telemetry signals; a 10 ms tick drives their timeouts, the 1 Hz heartbeat, the
// 3 s vehicle watchdog, and sends what they queued.
#include "transport/link_session.h"

#include <QElapsedTimer>
#include <QHostAddress>
#include <QMap>
#include <QSet>
#include <QTimer>
#include <cmath>
#include <map>
#include <span>

#include "planner/core/input_error.h"
#include "planner/link/autopilot.h"
#include "planner/link/command_client.h"
#include "planner/link/frame_codec.h"
#include "planner/link/mission_items.h"
#include "planner/link/mission_control.h"
#include "planner/link/mission_uploader.h"
#include "planner/link/vehicle_telemetry.h"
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
constexpr std::uint8_t kOwnLinkId = 0;       // the signature's link id: this station's one link
// A UDP listener decodes each sender apart until one is the vehicle; beyond this many senders
// before that, new ones are not decoded (a flood of source addresses costs no memory).
constexpr std::size_t kMaxUnboundSenders = 32;

QString endpoint(const QHostAddress& address, quint16 port) {
  return QStringLiteral("%1:%2").arg(address.toString()).arg(port);
}

void addDecoderStats(LinkStats& s, const mav::DecoderStats& d) {
  s.frames += d.frames;
  s.framesLost += d.framesLost;
  s.badCrc += d.badCrc;
  s.signedDropped += d.signedDropped;
  s.unsignedDropped += d.unsignedDropped;
  s.badSignature += d.badSignature;
  s.replayed += d.replayed;
  s.staleTimestamp += d.staleTimestamp;
}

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
  qRegisterMetaType<bd::VehicleInfo>("bd::VehicleInfo");
  qRegisterMetaType<bd::PathUpload>("bd::PathUpload");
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

  // What mission control queued goes out; its results and state become signals.
  void afterEvent() {
    for (const mav::Message& m : control.takeOutbox())
      send(m);
    const mav::UploadStatus& s = control.uploadStatus();
    if (control.uploadBusy() && s.acknowledged != lastAcknowledged) {
      lastAcknowledged = s.acknowledged;
      emit q->uploadProgress(s.acknowledged, s.total);
    }
    // The state first: a listener of uploadFinished or actionFinished finds it already current
    // (the Robot panel enables Start on Ready).
    const int missionState = static_cast<int>(control.state());
    if (missionState != shownMissionState) {
      shownMissionState = missionState;
      emit q->logLine(QStringLiteral("mission %1").arg(QLatin1String(
          mav::missionStateName(static_cast<mav::MissionState>(missionState)))));
      emit q->missionStateChanged(missionState);
    }
    for (const mav::ActionResult& r : control.takeResults())
      report(r);
  }

  void report(const mav::ActionResult& r) {
    // The result goes to its listeners (the Robot panel notes it in the user's language).
    const QString message = QString::fromStdString(r.message);
    if (r.action == mav::Action::Upload) {
      emit q->uploadFinished(r.ok, message);
      return;
    }
    if (!r.ok && r.action == mav::Action::Start &&
        control.startCheck() == mav::MissionControl::StartCheck::NeedsChoice)
      emit q->startNeedsChoice(message);
    emit q->actionFinished(static_cast<int>(r.action), r.ok, message);
  }

  static std::span<const std::uint8_t> spanOf(const QByteArray& bytes) {
    return {reinterpret_cast<const std::uint8_t*>(bytes.constData()),
            static_cast<std::size_t>(bytes.size())};
  }

  void onBytes(const QByteArray& bytes) {
    handleFrames(decoder.push(spanOf(bytes)));
  }

  // A UDP listener's datagram: decoded with its sender's decoder; the sender whose frames make a
  // vehicle of it becomes the transport's only peer.
  void onDatagram(const QByteArray& bytes, const QHostAddress& address, quint16 port) {
    const QString sender = endpoint(address, port);
    auto it = senderDecoders.find(sender);
    if (it == senderDecoders.end()) {
      if (senderDecoders.size() >= kMaxUnboundSenders)
        return;
      it = senderDecoders.emplace(sender, newDecoder()).first;
    }
    vehicleAdopted = false;
    handleFrames(it->second.push(spanOf(bytes)));
    if (vehicleAdopted && udpListener && !udpListener->hasPeer()) {
      udpListener->bindPeer(address, port);
      emit q->logLine(QStringLiteral("%1: bound to %2, the vehicle %3/%4's address")
                          .arg(udpListener->description(), sender)
                          .arg(vehicleSystem)
                          .arg(vehicleComponent));
      afterEvent();  // what waited for a peer (the first GCS heartbeat) can go now
    }
  }

  mav::FrameDecoder newDecoder() const {
    mav::FrameDecoder d;
    d.setVerification(signingKey, signingClock.get());
    return d;
  }

  // Builds the signing clock after a setSigning (a state-file error is the connection's failure)
  // and sets the encoder and the decoder to the key.
  void applySigning() {
    if (signingKey && (signingChanged || !signingClock)) {
      std::unique_ptr<mav::SigningClock> clock;
      if (signingClockFile.isEmpty())
        clock = std::make_unique<mav::SigningClock>(&mav::wallSigningTime);
      else
        clock = std::make_unique<mav::SigningClock>(&mav::wallSigningTime,
                                                    signingClockFile.toStdString());
      signingClock = std::move(clock);  // nothing points to the old one: disconnected
    }
    if (!signingKey)
      signingClock.reset();
    signingChanged = false;
    if (signingKey)
      encoder.setSigning(*signingKey, kOwnLinkId, signingClock.get());
    else
      encoder.clearSigning();
    decoder.setVerification(signingKey, signingClock.get());
  }

  void handleFrames(const std::vector<mav::Frame>& frames) {
    const Millis t = now();
    for (const mav::Frame& frame : frames) {
      const std::optional<mav::Message> message = mav::decodeMessage(frame);
      if (!message)
        continue;
      logMessage(QStringLiteral("<-"), *message, telemetryIn);
      if (const auto* h = std::get_if<mav::Heartbeat>(&*message))
        onHeartbeat(*h, frame, t);
      if (vehicleSystem == 0 || frame.sysid != vehicleSystem)
        continue;  // only the vehicle we talk to
      control.handle(*message, frame.sysid, frame.compid, t);
      std::visit([&](const auto& m) { onMessage(m, frame, t); }, *message);
    }
    afterEvent();
  }

  void ignoreOnce(const mav::Frame& frame, const QString& why) {
    const QString who = QStringLiteral("%1/%2").arg(frame.sysid).arg(frame.compid);
    if (ignoredSenders.contains(who))
      return;
    ignoredSenders.insert(who);
    emit q->logLine(QStringLiteral("ignoring %1: %2").arg(who, why));
  }

  // The vehicle is the first sender whose HEARTBEAT is an autopilot's (not a ground station, a
  // gimbal, a camera or a companion computer); it stays the vehicle until disconnected.
  void onHeartbeat(const mav::Heartbeat& m, const mav::Frame& frame, Millis t) {
    if (!mav::isAutopilotHeartbeat(m)) {
      if (m.type != mav::MAV_TYPE_GCS)
        ignoreOnce(frame, QStringLiteral("its HEARTBEAT (type %1, autopilot %2) is not a vehicle's")
                              .arg(m.type)
                              .arg(m.autopilot));
      return;
    }
    if (vehicleSystem != 0 && (frame.sysid != vehicleSystem || frame.compid != vehicleComponent)) {
      ignoreOnce(frame, QStringLiteral("a second vehicle on the link (talking to %1/%2)")
                            .arg(vehicleSystem)
                            .arg(vehicleComponent));
      return;
    }
    vehicleAdopted = vehicleAdopted || vehicleSystem == 0;
    vehicleSystem = frame.sysid;
    vehicleComponent = frame.compid;
    autopilot = mav::autopilotOf(m);
    lastHeartbeat = t;
    control.onVehicleHeartbeat(m, frame.sysid, frame.compid, t);
    showVehicle(m);  // before Online: a listener may send at once and ask what the vehicle is
    if (state == LinkState::WaitingForVehicle) {
      control.linkBack(t);
      setState(LinkState::Online, QStringLiteral("vehicle %1/%2 (%3)")
                                      .arg(frame.sysid)
                                      .arg(frame.compid)
                                      .arg(QLatin1String(mav::autopilotName(autopilot))));
    }
    requestPositionRates();
  }

  // ArduPilot streams its position at 1 Hz by default (SRx_POSITION), PX4 at 5 Hz: ask for 10 Hz
  // of GLOBAL_POSITION_INT and ATTITUDE (MAV_CMD_SET_MESSAGE_INTERVAL, microseconds).
  void requestPositionRates() {
    if (intervalsRequested || autopilot == mav::Autopilot::Generic)
      return;
    intervalsRequested = true;
    for (float id : {33.0f, 30.0f}) {
      mav::CommandLong c;
      c.targetSystem = vehicleSystem;
      c.targetComponent = vehicleComponent;
      c.command = mav::MAV_CMD_SET_MESSAGE_INTERVAL;
      c.param1 = id;
      c.param2 = 100000.0f;
      send(c);
    }
  }

  void showVehicle(const mav::Heartbeat& m) {
    const mav::VehicleStatus s = mav::vehicleStatusOf(m);
    VehicleInfo info;
    info.autopilot = QLatin1String(mav::autopilotName(s.autopilot));
    info.armed = s.armed;
    info.mode = QString::fromStdString(s.modeName);
    info.failsafe = s.systemStatus == mav::MAV_STATE_CRITICAL;
    info.system = vehicleSystem;
    info.component = vehicleComponent;
    if (info.autopilot == shownVehicle.autopilot && info.armed == shownVehicle.armed &&
        info.mode == shownVehicle.mode && info.failsafe == shownVehicle.failsafe &&
        info.system == shownVehicle.system)
      return;
    shownVehicle = info;
    emit q->vehicleChanged(info);
  }

  void emitPose(Point2 p, double theta) {
    emit q->poseReceived(p.x, p.y, theta);
  }
  void onMessage(const mav::Odometry& m, const mav::Frame&, Millis t) {
    if (m.frameId != mav::MAV_FRAME_LOCAL_NED || autopilot != mav::Autopilot::Generic)
      return;
    lastOdometry = t;
    const Pose2 pose = mav::mapFromNed(mav::NedPose{m.x, m.y, yawOf(m.q)});
    lastTheta = pose.theta;
    emitPose({pose.x, pose.y}, pose.theta);
  }
  void onMessage(const mav::LocalPositionNed& m, const mav::Frame&, Millis t) {
    // ArduPilot and PX4 give it in their EKF origin's frame: their position is
    // GLOBAL_POSITION_INT's.
    if (autopilot != mav::Autopilot::Generic || t - lastOdometry < kOdometryPreferred)
      return;  // ODOMETRY carries the heading as well; this one only the position
    const Point2 p = mav::mapFromNed(Eigen::Vector2d(m.x, m.y));
    const double speed = std::hypot(m.vx, m.vy);
    if (speed > 0.05)
      lastTheta = mav::mapThetaFromNedYaw(std::atan2(m.vy, m.vx));
    emitPose(p, lastTheta);
  }
  void onMessage(const mav::GlobalPositionInt& m, const mav::Frame&, Millis) {
    if (!plane) {
      if (!saidNoDatum)
        emit q->logLine(QStringLiteral(
            "GLOBAL_POSITION_INT not drawn: the map has no geodetic datum to place it"));
      saidNoDatum = true;
      return;
    }
    emitPose(mav::mapPointOf(m, *plane), lastTheta);
  }
  void onMessage(const mav::Attitude& m, const mav::Frame&, Millis) {
    if (plane)
      lastTheta = mav::mapThetaOf(m, *plane);
  }
  void onMessage(const mav::MissionCurrent& m, const mav::Frame&, Millis) {
    const int index = std::max(0, mav::pathIndexOfSeq(m.seq, control.encoding()));
    if (index == missionSeq && m.total == missionTotal)
      return;
    missionSeq = index;
    missionTotal = m.total;
    emit q->logLine(QStringLiteral("<- ") + describeMessage(m));
    emit q->missionCurrentChanged(index, m.total);
  }
  void onMessage(const mav::MissionItemReached& m, const mav::Frame&, Millis) {
    const int index = mav::pathIndexOfSeq(m.seq, control.encoding());
    if (index >= 0)
      emit q->itemReached(index);
  }
  void onMessage(const mav::StatusText& m, const mav::Frame&, Millis) {
    emit q->statusText(m.severity, QString::fromStdString(m.text));
  }
  template <typename Other>
  void onMessage(const Other&, const mav::Frame&, Millis) {}

  void onTick() {
    const Millis t = now();
    control.tick(t);
    if (t >= nextHeartbeat) {
      nextHeartbeat = t + kHeartbeatPeriod;
      mav::Heartbeat hb;
      hb.type = mav::MAV_TYPE_GCS;
      hb.autopilot = mav::MAV_AUTOPILOT_INVALID;
      hb.systemStatus = mav::MAV_STATE_ACTIVE;
      send(hb);
    }
    if (state == LinkState::Online && t - lastHeartbeat > kVehicleTimeout) {
      control.linkLost(t);
      setState(LinkState::WaitingForVehicle,
               QStringLiteral("no vehicle heartbeat for %1 s").arg(kVehicleTimeout / 1000));
    }
    summariseTelemetry(t);
    afterEvent();
  }

  LinkStats stats() const {
    LinkStats s;
    if (transport) {
      s.bytesIn = transport->bytesIn();
      s.bytesOut = transport->bytesOut();
    }
    addDecoderStats(s, decoder.stats());
    for (const auto& [sender, senderDecoder] : senderDecoders)
      addDecoderStats(s, senderDecoder.stats());
    if (udpListener)
      s.ignoredDatagrams = udpListener->ignoredDatagrams();
    s.heartbeatAge = lastHeartbeat < 0 ? -1.0 : (now() - lastHeartbeat) / 1000.0;
    return s;
  }

  void onTransportState(Transport::State transportState) {
    const Millis t = now();
    if (transportState == Transport::State::Lost) {
      control.linkLost(t);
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

  // An action needs a link; says why not.
  bool ready(mav::Action action) {
    if (transport && state != LinkState::Lost)
      return true;
    emit q->actionFinished(static_cast<int>(action), false,
                           transport ? QStringLiteral("link lost") : QStringLiteral("not connected"));
    return false;
  }

  template <class Call>
  void act(mav::Action action, Call call) {
    if (!ready(action))
      return;
    call(control, now());
    afterEvent();
  }

  void upload(const std::vector<mav::MissionItemInt>& items, const mav::MissionEncoding& encoding) {
    QString refusal;
    if (!transport)
      refusal = QStringLiteral("not connected");
    else if (state == LinkState::Lost)
      refusal = QStringLiteral("link lost");
    if (!refusal.isEmpty()) {
      emit q->uploadFinished(false, refusal);
      return;
    }
    lastAcknowledged = -1;
    emit q->logLine(QStringLiteral("upload of %1 items started (%2 frame%3)")
                        .arg(items.size())
                        .arg(QLatin1String(mav::missionFrameName(encoding.frame)),
                             encoding.homeItem ? QStringLiteral(", home at 0") : QString()));
    control.upload(items, encoding, now());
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
  m_impl->controlOptions.upload = options;
  m_impl->control = mav::MissionControl(m_impl->controlOptions);
}

void LinkSession::setCommandOptions(const mav::CommandOptions& options) {
  m_impl->controlOptions.command = options;
  m_impl->control = mav::MissionControl(m_impl->controlOptions);
}

void LinkSession::setControlOptions(const mav::ControlOptions& options) {
  m_impl->controlOptions = options;
  m_impl->control = mav::MissionControl(m_impl->controlOptions);
}

void LinkSession::setSigning(const std::optional<mav::SigningKey>& key, const QString& clockFile) {
  m_impl->signingKey = key;
  m_impl->signingClockFile = clockFile;
  m_impl->signingChanged = true;
}

bool LinkSession::provisionSigning(const mav::SigningKey& key, const QString& clockFile) {
  Impl& d = *m_impl;
  if (!d.transport || d.state != LinkState::Online)
    return false;
  mav::SetupSigning setup;
  setup.targetSystem = d.vehicleSystem;
  setup.targetComponent = d.vehicleComponent;
  setup.secretKey = key.bytes();
  setup.initialTimestamp = mav::wallSigningTime();
  d.send(setup);  // signed with the old key, if any, or not at all
  d.signingKey = key;
  d.signingClockFile = clockFile;
  d.signingChanged = true;
  d.applySigning();
  emit logLine(QStringLiteral("signing key sent to the vehicle (SETUP_SIGNING); the link is signed "
                              "from now on"));
  return true;
}

bool LinkSession::signing() const {
  return m_impl->signingKey.has_value();
}

LinkState LinkSession::state() const {
  return m_impl->state;
}
LinkStats LinkSession::stats() const {
  return m_impl->stats();
}
bool LinkSession::uploadBusy() const {
  return m_impl->control.uploadBusy();
}
int LinkSession::missionState() const {
  return static_cast<int>(m_impl->control.state());
}
VehicleInfo LinkSession::vehicle() const {
  return m_impl->shownVehicle;
}

void LinkSession::connectLink(const LinkConfig& config) {
  disconnectLink();
  Impl& d = *m_impl;
  d.config = config;
  d.decoder.reset();
  d.senderDecoders.clear();
  d.udpListener = nullptr;
  d.lastHeartbeat = -1;
  d.vehicleSystem = d.vehicleComponent = 0;
  d.autopilot = mav::Autopilot::Generic;
  d.intervalsRequested = false;
  d.ignoredSenders.clear();
  d.missionSeq = d.missionTotal = -1;
  d.control = mav::MissionControl(d.controlOptions);
  d.shownVehicle = VehicleInfo{};
  d.shownMissionState = -1;
  d.setState(LinkState::Connecting, describe(config));
  try {
    d.applySigning();
  } catch (const InputError& e) {
    d.setState(LinkState::Disconnected, QString::fromStdString(e.what()));
    return;
  }
  d.transport = makeTransport(config);
  Transport* t = d.transport.get();
  auto* udp = qobject_cast<UdpTransport*>(t);
  if (udp && udp->role() == UdpTransport::Role::Listen) {
    // Bound on the vehicle's first (verified) HEARTBEAT, not on the first datagram: a gimbal, a
    // stray tool or a sender without the key cannot take the port (PROTOCOL.md, "Transports").
    d.udpListener = udp;
    udp->setPeerBinding(UdpTransport::PeerBinding::Manual);
    connect(udp, &UdpTransport::datagramReceived, this,
            [this](const QByteArray& b, const QHostAddress& address, quint16 port) {
              m_impl->onDatagram(b, address, port);
            });
  } else {
    connect(t, &Transport::bytesReceived, this,
            [this](const QByteArray& b) { m_impl->onBytes(b); });
  }
  connect(t, &Transport::errorOccurred, this,
          [this](const QString& message) { m_impl->lastTransportError = message; });
  connect(t, &Transport::stateChanged, this,
          [this](Transport::State s) { m_impl->onTransportState(s); });
  // A second vehicle (or anyone) sending to our UDP port is dropped; the log says so once.
  if (udp)
    connect(udp, &UdpTransport::senderIgnored, this, &LinkSession::logLine);
  if (!t->open()) {
    const QString why = d.lastTransportError;
    d.transport.release()->deleteLater();
    d.udpListener = nullptr;
    d.setState(LinkState::Disconnected, why);
    return;
  }
  d.nextHeartbeat = d.now();
  if (d.signingKey)
    emit logLine(QStringLiteral("signing: every frame is signed, and only frames signed with the "
                                "key are read"));
  d.setState(LinkState::WaitingForVehicle, t->description());
  d.afterEvent();
  d.tickTimer->start();
  d.statsTimer->start();
}

void LinkSession::disconnectLink() {
  Impl& d = *m_impl;
  if (!d.transport)
    return;
  d.control.cancelUpload(d.now());
  d.afterEvent();
  d.control.linkLost(d.now());
  d.afterEvent();
  d.tickTimer->stop();
  d.statsTimer->stop();
  emit statsChanged(d.stats());
  // Deleted later: this may run inside one of the transport's own signals.
  d.transport->disconnect(this);
  d.transport->close();
  d.transport.release()->deleteLater();
  d.udpListener = nullptr;
  d.setState(LinkState::Disconnected, QString());
  d.shownVehicle = VehicleInfo{};
  emit vehicleChanged(d.shownVehicle);
}

void LinkSession::sendPath(const PathUpload& path) {
  Impl& d = *m_impl;
  if (path.datum)
    d.plane.emplace(*path.datum);
  mav::MissionEncoding encoding = mav::missionEncodingFor(d.autopilot, path.datum, path.frame);
  encoding.acceptanceRadius = path.acceptanceRadius;
  encoding.targetSystem = d.vehicleSystem != 0 ? d.vehicleSystem : 1;
  encoding.targetComponent = d.vehicleComponent != 0 ? d.vehicleComponent : 1;
  std::vector<mav::MissionItemInt> items;
  try {
    items = mav::encodeMission(path.worldPath, encoding);
  } catch (const std::exception& e) {
    emit uploadFinished(false, QString::fromUtf8(e.what()));
    return;
  }
  d.upload(items, encoding);
}

void LinkSession::setDatum(const std::optional<GeoDatum>& datum) {
  if (datum)
    m_impl->plane.emplace(*datum);
  else
    m_impl->plane.reset();
  m_impl->saidNoDatum = false;
}

void LinkSession::sendMission(const std::vector<mav::MissionItemInt>& items) {
  m_impl->upload(items, mav::MissionEncoding{});
}

void LinkSession::cancelUpload() {
  Impl& d = *m_impl;
  d.control.cancelUpload(d.now());
  d.afterEvent();
}

void LinkSession::startMission() {
  m_impl->act(mav::Action::Start, [](mav::MissionControl& c, Millis t) { c.start(t); });
}
void LinkSession::restartMission() {
  m_impl->act(mav::Action::Start, [](mav::MissionControl& c, Millis t) { c.restart(t); });
}
void LinkSession::resumeMission() {
  m_impl->act(mav::Action::Resume, [](mav::MissionControl& c, Millis t) { c.resume(t); });
}
void LinkSession::pauseMission() {
  m_impl->act(mav::Action::Pause, [](mav::MissionControl& c, Millis t) { c.pause(t); });
}
void LinkSession::continueMission() {
  m_impl->act(mav::Action::Continue, [](mav::MissionControl& c, Millis t) { c.proceed(t); });
}
void LinkSession::stopMission() {
  m_impl->act(mav::Action::Stop, [](mav::MissionControl& c, Millis t) { c.stop(t); });
}
void LinkSession::emergencyStop() {
  m_impl->act(mav::Action::EmergencyStop,
      [](mav::MissionControl& c, Millis t) { c.emergencyStop(t); });
}

}  // namespace bd
