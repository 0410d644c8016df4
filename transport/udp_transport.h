// SPDX-License-Identifier: MIT
// UDP as a Transport (QUdpSocket), in MAVLink's usual pair: Listen binds host:port and replies to
// whoever spoke last; Send binds an ephemeral port and sends to host:port.
#pragma once

#include <QHostAddress>
#include <QUdpSocket>

#include "transport/transport.h"

namespace bd {

class UdpTransport : public Transport {
  Q_OBJECT
 public:
  enum class Role { Listen, Send };

  UdpTransport(Role role, QString host, quint16 port, QObject* parent = nullptr);
  ~UdpTransport() override;

  bool open() override;
  void close() override;
  // Listen: false (and errorOccurred) until a peer has spoken.
  bool write(const QByteArray& bytes) override;
  QString description() const override;

  Role role() const { return m_role; }
  // The port bound (Listen: the given one, or the system's choice when 0; Send: the ephemeral one).
  quint16 localPort() const;
  bool hasPeer() const { return m_peerPort != 0; }

 private:
  void onReadyRead();

  Role m_role;
  QString m_host;
  quint16 m_port;
  QUdpSocket* m_socket;
  QHostAddress m_peer;
  quint16 m_peerPort = 0;
};

}  // namespace bd
