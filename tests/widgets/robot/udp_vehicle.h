// SPDX-License-Identifier: MIT
// An in-process robot for the Robot panel's tests: the simulator's core (SimulatedVehicle) behind
// the MAVLink codec on a UdpTransport that sends to the panel's listening port, as
// bulldozer-robot-sim does, ticked every 10 ms on the test's thread against a monotonic clock.
#pragma once

#include <QElapsedTimer>
#include <QHostAddress>
#include <QTimer>
#include <QUdpSocket>
#include <optional>

#include "planner/link/frame_codec.h"
#include "planner/link/simulated_vehicle.h"
#include "transport/udp_transport.h"

namespace bd::test {

// A UDP port on 127.0.0.1 nobody uses right now.
inline quint16 freeUdpPort() {
  QUdpSocket socket;
  socket.bind(QHostAddress::LocalHost, 0);
  return socket.localPort();
}

class UdpVehicle {
 public:
  UdpVehicle(quint16 port, mav::VehicleOptions options)
      : m_transport(UdpTransport::Role::Send, QStringLiteral("127.0.0.1"), port),
        m_encoder(options.system, options.component),
        m_vehicle(options) {
    QObject::connect(&m_transport, &Transport::bytesReceived, &m_transport,
                     [this](const QByteArray& bytes) { receive(bytes); });
    QObject::connect(&m_tick, &QTimer::timeout, &m_transport, [this] { tick(); });
    m_tick.setInterval(10);
  }

  // Opens the transport and starts the clock; the first heartbeat announces the robot.
  bool start() {
    if (!m_transport.open())
      return false;
    m_clock.start();
    m_tick.start();
    tick();
    return true;
  }
  // The robot falls silent (no tick, no bytes either way), as when it loses power.
  void silence() {
    m_tick.stop();
    m_transport.close();
  }

  const mav::SimulatedVehicle& vehicle() const { return m_vehicle; }

 private:
  mav::Millis now() const { return m_clock.elapsed(); }
  void receive(const QByteArray& bytes) {
    const auto* data = reinterpret_cast<const std::uint8_t*>(bytes.constData());
    for (const mav::Frame& frame : m_decoder.push({data, static_cast<std::size_t>(bytes.size())}))
      if (const std::optional<mav::Message> message = mav::decodeMessage(frame))
        m_vehicle.handle(*message, frame.sysid, frame.compid, now());
    flush();
  }
  void tick() {
    m_vehicle.tick(now());
    flush();
  }
  void flush() {
    std::vector<std::uint8_t> out;
    for (const mav::Message& m : m_vehicle.takeOutbox())
      m_encoder.encode(m, out);
    if (!out.empty())
      m_transport.write(
          QByteArray(reinterpret_cast<const char*>(out.data()), static_cast<qsizetype>(out.size())));
  }

  UdpTransport m_transport;
  mav::FrameEncoder m_encoder;
  mav::FrameDecoder m_decoder;
  mav::SimulatedVehicle m_vehicle;
  QTimer m_tick;
  QElapsedTimer m_clock;
};

}  // namespace bd::test
