// SPDX-License-Identifier: MIT
// Test support: an in-process vehicle on a transport (a pty master, a UDP sender or a TCP
// listener): the planner's MissionReceiver behind the MAVLink codec, 1 Hz heartbeats,
// COMMAND_ACKs with a chosen result, and whatever else a test sends by hand. Header-only so that
// any Qt test binary can use it.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>
#include <span>
#include <vector>

#include "planner/link/frame_codec.h"
#include "planner/link/mission_receiver.h"
#include "transport/transport.h"

namespace bd::test {

class TestVehicle : public QObject {
 public:
  explicit TestVehicle(Transport& transport, mav::ReceiverOptions options = {})
      : m_transport(transport), m_receiver(1, 1, options), m_tick(new QTimer(this)) {
    m_clock.start();
    connect(&transport, &Transport::bytesReceived, this,
            [this](const QByteArray& bytes) { onBytes(bytes); });
    m_tick->setInterval(10);
    connect(m_tick, &QTimer::timeout, this, [this] { onTick(); });
    m_tick->start();
  }

  void setHeartbeats(bool on) { m_heartbeats = on; }
  void setAnswering(bool on) { m_answering = on; }  // false: a vehicle that hears but is silent
  void setCommandResult(std::uint8_t result) { m_commandResult = result; }

  void send(const mav::Message& message) {
    if (!m_transport.canWrite())
      return;
    const std::vector<std::uint8_t> frame = m_encoder.encode(message);
    m_transport.write(QByteArray(reinterpret_cast<const char*>(frame.data()),
                                 static_cast<qsizetype>(frame.size())));
  }

  const mav::MissionReceiver& receiver() const { return m_receiver; }
  const std::vector<mav::Message>& received() const { return m_received; }
  template <typename T>
  int count() const {
    int n = 0;
    for (const mav::Message& m : m_received)
      n += std::holds_alternative<T>(m) ? 1 : 0;
    return n;
  }

 private:
  mav::Millis now() const { return m_clock.elapsed(); }

  void onBytes(const QByteArray& bytes) {
    const auto* data = reinterpret_cast<const std::uint8_t*>(bytes.constData());
    for (const mav::Frame& frame : m_decoder.push(std::span(data, bytes.size()))) {
      const std::optional<mav::Message> message = mav::decodeMessage(frame);
      if (!message)
        continue;
      m_received.push_back(*message);
      if (!m_answering)
        continue;
      m_receiver.handle(*message, frame.sysid, frame.compid, now());
      if (const auto* command = std::get_if<mav::CommandLong>(&*message)) {
        mav::CommandAck ack;
        ack.command = command->command;
        ack.result = m_commandResult;
        ack.targetSystem = frame.sysid;
        ack.targetComponent = frame.compid;
        send(ack);
      }
    }
    flush();
  }

  void onTick() {
    m_receiver.tick(now());
    if (m_heartbeats && now() >= m_nextHeartbeat) {
      m_nextHeartbeat = now() + 1000;
      mav::Heartbeat hb;
      hb.type = mav::MAV_TYPE_GROUND_ROVER;
      hb.autopilot = mav::MAV_AUTOPILOT_GENERIC;
      hb.systemStatus = mav::MAV_STATE_STANDBY;
      send(hb);
    }
    flush();
  }

  void flush() {
    for (const mav::Message& m : m_receiver.takeOutbox()) {
      if (m_answering)
        send(m);
    }
  }

  Transport& m_transport;
  mav::MissionReceiver m_receiver;
  mav::FrameEncoder m_encoder{1, 1};
  mav::FrameDecoder m_decoder;
  std::vector<mav::Message> m_received;
  QElapsedTimer m_clock;
  QTimer* m_tick;
  mav::Millis m_nextHeartbeat = 0;
  bool m_heartbeats = true;
  bool m_answering = true;
  std::uint8_t m_commandResult = mav::MAV_RESULT_ACCEPTED;
};

}  // namespace bd::test
