// SPDX-License-Identifier: MIT
// A port on 127.0.0.1 that was free a moment ago, for the tests that link two ends over TCP or
// UDP (transport, command-line and widget tests): the probe opens port 0 and reads back the port
// the system chose, then closes it.
#pragma once

#include <QNetworkProxy>
#include <QTcpServer>
#include <QUdpSocket>
#include <type_traits>

namespace bd::test {

// `Probe`: QTcpServer (listens) or QUdpSocket (binds).
template <class Probe>
quint16 freePort() {
  Probe probe;
  probe.setProxy(QNetworkProxy::NoProxy);  // as the transports: no libproxy lookup on listen/bind
  if constexpr (std::is_same_v<Probe, QTcpServer>) {
    probe.listen(QHostAddress::LocalHost, 0);
    return probe.serverPort();
  } else {
    probe.bind(QHostAddress::LocalHost, 0);
    return probe.localPort();
  }
}

inline quint16 freeTcpPort() {
  return freePort<QTcpServer>();
}
inline quint16 freeUdpPort() {
  return freePort<QUdpSocket>();
}

}  // namespace bd::test
