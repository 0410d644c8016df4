// SPDX-License-Identifier: MIT
// A UDP port on 127.0.0.1 that was free a moment ago, for the tests that link two ends over UDP
// (transport, command-line and widget tests).
#pragma once

#include <QNetworkProxy>
#include <QUdpSocket>

namespace bd::test {

inline quint16 freeUdpPort() {
  QUdpSocket probe;
  probe.setProxy(QNetworkProxy::NoProxy);  // as UdpTransport: no libproxy lookup on bind
  probe.bind(QHostAddress::LocalHost, 0);
  return probe.localPort();
}

}  // namespace bd::test
