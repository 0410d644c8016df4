// SPDX-License-Identifier: MIT
// LinkSession's calls: options, signing, connecting and disconnecting, uploads and the robot
// actions, each handed to its Impl (link_session_impl.h).
#include "transport/link_session.h"

#include "planner/core/input_error.h"
#include "planner/link/command_client.h"
#include "planner/link/mission_uploader.h"
#include "transport/link_session_impl.h"

namespace bd {

using mav::Millis;

LinkSession::LinkSession(QObject* parent) : LinkApi(parent), m_impl(std::make_unique<Impl>(this)) {
  registerLinkMetaTypes();
  m_impl->clock.start();
  m_impl->tickTimer = new QTimer(this);
  m_impl->tickTimer->setInterval(Impl::kTickMs);
  connect(m_impl->tickTimer, &QTimer::timeout, this, [this] { m_impl->onTick(); });
  m_impl->statsTimer = new QTimer(this);
  m_impl->statsTimer->setInterval(Impl::kStatsMs);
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
mav::MissionState LinkSession::missionState() const {
  return m_impl->control.state();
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
