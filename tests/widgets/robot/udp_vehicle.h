// SPDX-License-Identifier: MIT
// An in-process robot for the Robot panel's tests: the simulator's own wiring (VehicleLink: the
// codec and a SimulatedVehicle on a 10 ms tick) on a UdpTransport that sends to the panel's
// listening port, as `bulldozer-robot-sim --udp` does, on the test's thread.
#pragma once

#include <QHostAddress>
#include <QUdpSocket>
#include <memory>

#include "tests/support/free_port.h"
#include "transport/udp_transport.h"
#include "transport/vehicle_link.h"

namespace bd::test {

inline std::unique_ptr<VehicleLink> makeUdpVehicle(quint16 port, mav::VehicleOptions options) {
  return std::make_unique<VehicleLink>(
      std::move(options),
      std::make_unique<UdpTransport>(UdpTransport::Role::Send, QStringLiteral("127.0.0.1"), port));
}

}  // namespace bd::test
