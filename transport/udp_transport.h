// SPDX-License-Identifier: MIT
// UDP as a Transport (QUdpSocket), in MAVLink's usual pair: Listen binds host:port and answers the
// first peer that sends to it (and no one else); Send binds an ephemeral port and sends to
// host:port.
#pragma once

#include <QHostAddress>
#include <QSet>
#include <QUdpSocket>

#include "transport/transport.h"

namespace bd {

class UdpTransport : public Transport {
  Q_OBJECT
 public:
  enum class Role { Listen, Send };
  // Listen: who becomes the peer. FirstSender (the default): the sender of the first datagram,
  // until unbindPeer() or close(). Manual: nobody by itself: until bindPeer(), every datagram is
  // delivered (lastSenderAddress/Port() name its sender while bytesReceived runs) and write() has
  // no peer, so that the caller can bind on what it decides is its vehicle (e.g. the first valid
  // HEARTBEAT). Once bound, datagrams from any other address:port are dropped and counted.
  enum class PeerBinding { FirstSender, Manual };

  UdpTransport(Role role, QString host, quint16 port, QObject* parent = nullptr);
  ~UdpTransport() override;

  bool open() override;
  void close() override;
  // Listen: false (and errorOccurred) until a peer is bound.
  bool write(const QByteArray& bytes) override;
  bool canWrite() const override;
  QString description() const override;

  Role role() const { return m_role; }
  // The port bound (Listen: the given one, or the system's choice when 0; Send: the ephemeral one).
  quint16 localPort() const;

  void setPeerBinding(PeerBinding binding) { m_binding = binding; }
  PeerBinding peerBinding() const { return m_binding; }
  // Listen: answer address:port, and only it, from now on.
  void bindPeer(const QHostAddress& address, quint16 port);
  // Listen: forget the peer (FirstSender: the next sender is bound).
  void unbindPeer();
  bool hasPeer() const { return m_peerPort != 0; }
  QHostAddress peerAddress() const { return m_peer; }
  quint16 peerPort() const { return m_peerPort; }
  QHostAddress lastSenderAddress() const { return m_lastSender; }
  quint16 lastSenderPort() const { return m_lastSenderPort; }
  // Listen: datagrams dropped because they came from someone other than the bound peer.
  qint64 ignoredDatagrams() const { return m_ignoredDatagrams; }

 signals:
  // Listen: datagrams from `sender` are being dropped (once per sender until unbindPeer or close):
  // "udp listen 127.0.0.1:14550: ignoring datagrams from 127.0.0.1:40123 (bound to
  // 127.0.0.1:40111)".
  void senderIgnored(const QString& message);
  // Every datagram delivered, with its sender, just before the same bytes go out on
  // bytesReceived: a Manual listener's caller decodes per sender until it binds one.
  void datagramReceived(const QByteArray& bytes, const QHostAddress& sender, quint16 senderPort);

 private:
  void onReadyRead();
  // Listen: whether a datagram from address:port is for us (binding its sender if it is the first).
  bool accept(const QHostAddress& address, quint16 port);

  Role m_role;
  QString m_host;
  quint16 m_port;
  QUdpSocket* m_socket;
  PeerBinding m_binding = PeerBinding::FirstSender;
  QHostAddress m_peer;
  quint16 m_peerPort = 0;
  QHostAddress m_lastSender;
  quint16 m_lastSenderPort = 0;
  qint64 m_ignoredDatagrams = 0;
  QSet<QString> m_reportedSenders;
};

}  // namespace bd
