// SPDX-License-Identifier: MIT
// A TCP port on 127.0.0.1 that was free a moment ago, for the tests that link two ends over TCP
// (transport and command-line tests).
#pragma once

#include <QNetworkProxy>
#include <QTcpServer>

namespace bd::test {

inline quint16 freeTcpPort() {
  QTcpServer probe;
  probe.setProxy(QNetworkProxy::NoProxy);  // as TcpTransport: no libproxy lookup on listen
  probe.listen(QHostAddress::LocalHost, 0);
  return probe.serverPort();
}

}  // namespace bd::test
