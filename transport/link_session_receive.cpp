// SPDX-License-Identifier: MIT
// LinkSession::Impl: what the vehicle sends: bytes (serial, TCP) and datagrams (a UDP listener,
// one decoder per sender until one is the vehicle) become frames and messages; the first
// autopilot's HEARTBEAT makes the vehicle; its telemetry becomes map-frame poses (ODOMETRY or
// LOCAL_POSITION_NED from a generic vehicle, GLOBAL_POSITION_INT and ATTITUDE through the map's
// datum), its mission progress and its status texts become signals.
#include <cmath>

#include "planner/link/vehicle_telemetry.h"
#include "transport/link_session_impl.h"
#include "transport/message_log.h"

namespace bd {

namespace {

QString endpoint(const QHostAddress& address, quint16 port) {
  return QStringLiteral("%1:%2").arg(address.toString()).arg(port);
}

// ODOMETRY's quaternion (w, x, y, z; body to NED) -> yaw about down.
double yawOf(const std::array<float, 4>& q) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  return std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
}

}  // namespace

std::span<const std::uint8_t> LinkSession::Impl::spanOf(const QByteArray& bytes) {
  return {reinterpret_cast<const std::uint8_t*>(bytes.constData()),
          static_cast<std::size_t>(bytes.size())};
}

void LinkSession::Impl::onBytes(const QByteArray& bytes) {
  handleFrames(decoder.push(spanOf(bytes)));
}

// A UDP listener's datagram: decoded with its sender's decoder; the sender whose frames make a
// vehicle of it becomes the transport's only peer.
void LinkSession::Impl::onDatagram(const QByteArray& bytes, const QHostAddress& address, quint16 port) {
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

void LinkSession::Impl::handleFrames(const std::vector<mav::Frame>& frames) {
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

void LinkSession::Impl::ignoreOnce(const mav::Frame& frame, const QString& why) {
  const QString who = QStringLiteral("%1/%2").arg(frame.sysid).arg(frame.compid);
  if (ignoredSenders.contains(who))
    return;
  ignoredSenders.insert(who);
  emit q->logLine(QStringLiteral("ignoring %1: %2").arg(who, why));
}

// The vehicle is the first sender whose HEARTBEAT is an autopilot's (not a ground station, a
// gimbal, a camera or a companion computer); it stays the vehicle until disconnected.
void LinkSession::Impl::onHeartbeat(const mav::Heartbeat& m, const mav::Frame& frame, Millis t) {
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
void LinkSession::Impl::requestPositionRates() {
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

void LinkSession::Impl::showVehicle(const mav::Heartbeat& m) {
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

void LinkSession::Impl::emitPose(Point2 p, double theta) {
  emit q->poseReceived(p.x, p.y, theta);
}

void LinkSession::Impl::onMessage(const mav::Odometry& m, const mav::Frame&, Millis t) {
  if (m.frameId != mav::MAV_FRAME_LOCAL_NED || autopilot != mav::Autopilot::Generic)
    return;
  lastOdometry = t;
  const Pose2 pose = mav::mapFromNed(mav::NedPose{m.x, m.y, yawOf(m.q)});
  lastTheta = pose.theta;
  emitPose({pose.x, pose.y}, pose.theta);
}

void LinkSession::Impl::onMessage(const mav::LocalPositionNed& m, const mav::Frame&, Millis t) {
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

void LinkSession::Impl::onMessage(const mav::GlobalPositionInt& m, const mav::Frame&, Millis) {
  if (!plane) {
    if (!saidNoDatum)
      emit q->logLine(QStringLiteral(
          "GLOBAL_POSITION_INT not drawn: the map has no geodetic datum to place it"));
    saidNoDatum = true;
    return;
  }
  emitPose(mav::mapPointOf(m, *plane), lastTheta);
}

void LinkSession::Impl::onMessage(const mav::Attitude& m, const mav::Frame&, Millis) {
  if (plane)
    lastTheta = mav::mapThetaOf(m, *plane);
}

void LinkSession::Impl::onMessage(const mav::MissionCurrent& m, const mav::Frame&, Millis) {
  const int index = std::max(0, mav::pathIndexOfSeq(m.seq, control.encoding()));
  if (index == missionSeq && m.total == missionTotal)
    return;
  missionSeq = index;
  missionTotal = m.total;
  emit q->logLine(QStringLiteral("<- ") + describeMessage(m));
  emit q->missionCurrentChanged(index, m.total);
}

void LinkSession::Impl::onMessage(const mav::MissionItemReached& m, const mav::Frame&, Millis) {
  const int index = mav::pathIndexOfSeq(m.seq, control.encoding());
  if (index >= 0)
    emit q->itemReached(index);
}

void LinkSession::Impl::onMessage(const mav::StatusText& m, const mav::Frame&, Millis) {
  emit q->statusText(m.severity, QString::fromStdString(m.text));
}

}  // namespace bd
