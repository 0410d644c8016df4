// SPDX-License-Identifier: MIT
// TCP as a Transport (QTcpSocket, never through a system proxy), in two roles: Client connects to
// host:port (the workstation, e.g. to ArduPilot SITL's TCP 5760) and reconnects every 500 ms after
// a loss; Listen (the simulator's --tcp-listen) serves one client at a time on host:port.
#pragma once

#include <QElapsedTimer>
#include <QHostAddress>
#include <QSet>
#include <QString>
#include <QTcpServer>
#include <QTcpSocket>
#include <QTimer>

#include "transport/transport.h"

namespace bd {

class TcpTransport : public Transport {
  Q_OBJECT
 public:
  enum class Role { Client, Listen };

  TcpTransport(Role role, QString host, quint16 port, QObject* parent = nullptr);
  ~TcpTransport() override;

  // Client: connects and WAITS for the connection, up to connectTimeout (default 3000 ms): true
  // when connected (Open, usable at once); false with one errorOccurred line such as
  // "tcp 127.0.0.1:5760: connection refused" and the state Closed. Blocking keeps the contract
  // every transport has (true means usable, false says why), so a simulator that is not running
  // is a clear failure instead of a session waiting on a link that never was; a refused
  // connection on a reachable host answers at once, only an unreachable host waits the timeout.
  // After that, a connection the peer closes (or a network error) is Lost, with the reason on
  // errorOccurred, and a connection is tried again every reconnectInterval (default 500 ms), in
  // the background, until it is back (Open) or close(); the failed retries say nothing, nor does
  // a retry that a busy listener accepts and closes at once, silent, for the same reason again.
  // Listen: listens on host:port (port 0: the system's choice, see localPort()): true when
  // listening (Open); a client need not be there yet.
  bool open() override;
  void close() override;
  // Listen: false (and errorOccurred) while no client is connected.
  bool write(const QByteArray& bytes) override;
  bool canWrite() const override;
  // "tcp 127.0.0.1:5760", "tcp listen 127.0.0.1:5760" (the port listened on, when open).
  QString description() const override;

  Role role() const { return m_role; }
  // Listen: the port listened on; Client: the local (ephemeral) port while connected; else 0.
  quint16 localPort() const;
  // Listen: a client is connected now.
  bool hasClient() const { return m_client != nullptr; }
  // Listen: connections refused because a client was already being served.
  qint64 refusedClients() const { return m_refusedClients; }

  void setConnectTimeout(int ms) { m_connectTimeoutMs = ms; }
  void setReconnectInterval(int ms);

 signals:
  // Listen: a client was accepted, or the one served went away ("127.0.0.1:40111").
  void clientConnected(const QString& peer);
  void clientDisconnected(const QString& peer);

 private:
  bool openClient();
  bool openListener();
  void onSocketError(QAbstractSocket::SocketError error);
  void onSocketDisconnected();
  void onConnected();
  void lose(const QString& why);
  void tryReconnect();
  void onNewConnection();
  void onClientGone();
  void onReadyRead(QTcpSocket* socket);
  void dropClient();

  Role m_role;
  QString m_host;
  quint16 m_port;
  QHostAddress m_address;  // m_host resolved by open()
  int m_connectTimeoutMs = 3000;
  // Client.
  QTcpSocket* m_socket = nullptr;
  QTimer* m_reconnectTimer;  // children, so that moveToThread takes them along
  QElapsedTimer m_attempt;   // since the current reconnect attempt began
  // Listen.
  QTcpServer* m_server = nullptr;
  QTcpSocket* m_client = nullptr;
  QString m_clientName;
  QSet<QString> m_refusedHosts;  // reported once each while the same client is served
  qint64 m_refusedClients = 0;
  // Client: the last loss reported, and bytesIn() when the connection was (re)made: a listener
  // that takes each retry and closes it at once (it serves someone else) is reported once.
  QString m_lastLoss;
  qint64 m_bytesInAtConnect = 0;
};

}  // namespace bd
