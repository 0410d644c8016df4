// SPDX-License-Identifier: MIT
// An in-process robot for the Robot panel's tests: the simulator's own wiring (VehicleLink: the
// codec and a SimulatedVehicle on a 10 ms tick) on a UdpTransport that sends to the panel's
// listening port, as `bulldozer-robot-sim --udp` does, on the test's thread.
#pragma once

#include <QHostAddress>
#include <QUdpSocket>
#include <memory>

#include "transport/udp_transport.h"
#include "transport/vehicle_link.h"

namespace bd::test {

// A UDP port on 127.0.0.1 nobody uses right now.
inline quint16 freeUdpPort() {
  QUdpSocket socket;
  socket.bind(QHostAddress::LocalHost, 0);
  return socket.localPort();
}

inline std::unique_ptr<VehicleLink> makeUdpVehicle(quint16 port, mav::VehicleOptions options) {
  return std::make_unique<VehicleLink>(
      std::move(options),
      std::make_unique<UdpTransport>(UdpTransport::Role::Send, QStringLiteral("127.0.0.1"), port));
}

}  // namespace bd::test
