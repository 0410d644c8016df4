// SPDX-License-Identifier: MIT
// LinkSession::Impl: the session's state and its signals, what goes out (frames, the heartbeat,
// the telemetry summary in the log), mission control's results as signals, the signing set-up,
// the 10 ms tick and the link's counters.
#include "transport/link_session_impl.h"

#include "planner/core/input_error.h"
#include "transport/message_log.h"

namespace bd {

namespace {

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

}  // namespace

void LinkSession::Impl::setState(LinkState next, const QString& detail) {
  if (next == state)
    return;
  state = next;
  emit q->logLine(QStringLiteral("link %1%2")
                      .arg(QLatin1String(linkStateName(next)),
                           detail.isEmpty() ? QString() : QStringLiteral(": ") + detail));
  emit q->stateChanged(next, detail);
}

void LinkSession::Impl::send(const mav::Message& message) {
  if (!canSend())
    return;
  std::vector<std::uint8_t> frame;
  encoder.encode(message, frame);
  transport->write(QByteArray(reinterpret_cast<const char*>(frame.data()),
                              static_cast<qsizetype>(frame.size())));
  logMessage(QStringLiteral("->"), message, telemetryOut);
}

void LinkSession::Impl::logMessage(const QString& arrow, const mav::Message& message, QMap<QString, int>& counts) {
  if (isPeriodicTelemetry(message)) {
    ++counts[QLatin1String(mav::messageName(message))];
    return;
  }
  emit q->logLine(arrow + QLatin1Char(' ') + describeMessage(message));
}

void LinkSession::Impl::summariseTelemetry(Millis t) {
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
void LinkSession::Impl::afterEvent() {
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

void LinkSession::Impl::report(const mav::ActionResult& r) {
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

mav::FrameDecoder LinkSession::Impl::newDecoder() const {
  mav::FrameDecoder d;
  d.setVerification(signingKey, signingClock.get());
  return d;
}

// Builds the signing clock after a setSigning (a state-file error is the connection's failure)
// and sets the encoder and the decoder to the key.
void LinkSession::Impl::applySigning() {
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

void LinkSession::Impl::onTick() {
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

LinkStats LinkSession::Impl::stats() const {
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

void LinkSession::Impl::onTransportState(Transport::State transportState) {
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

// An action needs a link; says why not.
bool LinkSession::Impl::ready(mav::Action action) {
  if (transport && state != LinkState::Lost)
    return true;
  emit q->actionFinished(static_cast<int>(action), false,
                         transport ? QStringLiteral("link lost") : QStringLiteral("not connected"));
  return false;
}

void LinkSession::Impl::upload(const std::vector<mav::MissionItemInt>& items, const mav::MissionEncoding& encoding) {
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

}  // namespace bd
