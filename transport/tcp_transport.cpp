// SPDX-License-Identifier: MIT
// TcpTransport: a client that connects with a bounded wait and reconnects in the background after
// a loss, or a listener that serves one client at a time and closes any other at once.
#include "transport/tcp_transport.h"

#include <QNetworkProxy>

#include "transport/resolve_host.h"

namespace bd {
namespace {

QString peerOf(const QTcpSocket& socket) {
  return QStringLiteral("%1:%2").arg(socket.peerAddress().toString()).arg(socket.peerPort());
}

// One short phrase for the failures a user meets; Qt's own wording for the rest.
QString reasonOf(const QTcpSocket& socket, int connectTimeoutMs) {
  switch (socket.error()) {
    case QAbstractSocket::ConnectionRefusedError:
      return QStringLiteral("connection refused");
    case QAbstractSocket::RemoteHostClosedError:
      return QStringLiteral("the peer closed the connection");
    case QAbstractSocket::HostNotFoundError:
      return QStringLiteral("host not found");
    case QAbstractSocket::SocketTimeoutError:
      return QStringLiteral("no connection within %1 ms").arg(connectTimeoutMs);
    default:
      return socket.errorString();
  }
}

}  // namespace

TcpTransport::TcpTransport(Role role, QString host, quint16 port, QObject* parent)
    : Transport(parent),
      m_role(role),
      m_host(std::move(host)),
      m_port(port),
      m_reconnectTimer(new QTimer(this)) {
  m_reconnectTimer->setInterval(500);
  connect(m_reconnectTimer, &QTimer::timeout, this, &TcpTransport::tryReconnect);
  // A robot's link goes straight to it, never through a system proxy (without this Qt asks
  // libproxy for one, on a thread of its own: see UdpTransport).
  if (m_role == Role::Client) {
    m_socket = new QTcpSocket(this);
    m_socket->setProxy(QNetworkProxy::NoProxy);
    connect(m_socket, &QTcpSocket::readyRead, this, [this] { onReadyRead(m_socket); });
    connect(m_socket, &QTcpSocket::errorOccurred, this, &TcpTransport::onSocketError);
    connect(m_socket, &QTcpSocket::disconnected, this, &TcpTransport::onSocketDisconnected);
    connect(m_socket, &QTcpSocket::connected, this, &TcpTransport::onConnected);
  } else {
    m_server = new QTcpServer(this);
    m_server->setProxy(QNetworkProxy::NoProxy);
    connect(m_server, &QTcpServer::newConnection, this, &TcpTransport::onNewConnection);
  }
}

TcpTransport::~TcpTransport() {
  close();
}

bool TcpTransport::open() {
  if (state() == State::Open)
    return true;
  close();  // a Lost client stops retrying; open() starts afresh
  m_address = resolveHost(m_host);
  if (m_address.isNull()) {
    emit errorOccurred(QStringLiteral("%1: cannot resolve host '%2'").arg(description(), m_host));
    return false;
  }
  if (!(m_role == Role::Client ? openClient() : openListener()))
    return false;
  setState(State::Open);
  return true;
}

bool TcpTransport::openClient() {
  m_lastLoss.clear();
  m_socket->connectToHost(m_address, m_port);
  if (m_socket->waitForConnected(m_connectTimeoutMs)) {
    m_bytesInAtConnect = bytesIn();
    return true;
  }
  const QString why = reasonOf(*m_socket, m_connectTimeoutMs);
  m_socket->abort();
  emit errorOccurred(QStringLiteral("%1: %2").arg(description(), why));
  return false;
}

bool TcpTransport::openListener() {
  if (m_server->listen(m_address, m_port))
    return true;
  emit errorOccurred(QStringLiteral("%1: %2").arg(description(), m_server->errorString()));
  return false;
}

void TcpTransport::close() {
  m_reconnectTimer->stop();
  if (m_socket)
    m_socket->abort();
  if (m_server) {
    dropClient();
    m_server->close();
  }
  m_refusedHosts.clear();
  setState(State::Closed);
}

bool TcpTransport::canWrite() const {
  return state() == State::Open && (m_role == Role::Client || m_client);
}

bool TcpTransport::write(const QByteArray& bytes) {
  if (!canWrite()) {
    emit errorOccurred(QStringLiteral("%1: %2").arg(
        description(), state() == State::Open ? QStringLiteral("no client is connected")
                                              : QStringLiteral("not connected")));
    return false;
  }
  QTcpSocket* socket = m_role == Role::Client ? m_socket : m_client;
  const qint64 written = socket->write(bytes);
  if (written > 0)
    countOut(written);
  return written == bytes.size();
}

QString TcpTransport::description() const {
  if (m_role == Role::Client)
    return QStringLiteral("tcp %1:%2").arg(m_host).arg(m_port);
  const quint16 port = m_server->isListening() ? m_server->serverPort() : m_port;
  return QStringLiteral("tcp listen %1:%2").arg(m_host).arg(port);
}

quint16 TcpTransport::localPort() const {
  if (m_role == Role::Listen)
    return m_server->isListening() ? m_server->serverPort() : 0;
  return m_socket->state() == QAbstractSocket::ConnectedState ? m_socket->localPort() : 0;
}

void TcpTransport::setReconnectInterval(int ms) {
  m_reconnectTimer->setInterval(ms);
}

void TcpTransport::onReadyRead(QTcpSocket* socket) {
  const QByteArray bytes = socket->readAll();
  if (bytes.isEmpty())
    return;
  countIn(bytes.size());
  emit bytesReceived(bytes);
}

// ---- client: loss and reconnection ---------------------------------------------------------

void TcpTransport::onSocketError(QAbstractSocket::SocketError) {
  // While Lost, a failed retry is expected (the peer is not back yet): the timer tries again.
  if (state() != State::Open)
    return;
  const QString why = reasonOf(*m_socket, m_connectTimeoutMs);
  // Qt: reconnect from the event loop, not inside the socket's own error signal.
  QMetaObject::invokeMethod(
      this, [this, why] { lose(why); }, Qt::QueuedConnection);
}

void TcpTransport::onSocketDisconnected() {
  if (state() != State::Open)
    return;
  QMetaObject::invokeMethod(
      this, [this] { lose(QStringLiteral("the peer closed the connection")); },
      Qt::QueuedConnection);
}

void TcpTransport::lose(const QString& why) {
  if (state() != State::Open)
    return;  // the error and the disconnection of one loss both lead here; the first counts
  m_socket->abort();
  const QString message = QStringLiteral("%1: connection lost (%2)").arg(description(), why);
  if (message != m_lastLoss || bytesIn() != m_bytesInAtConnect)
    emit errorOccurred(message);
  m_lastLoss = message;
  setState(State::Lost);
  m_reconnectTimer->start();
}

void TcpTransport::tryReconnect() {
  if (state() != State::Lost) {
    m_reconnectTimer->stop();
    return;
  }
  switch (m_socket->state()) {
    case QAbstractSocket::UnconnectedState:
      m_attempt.start();
      m_socket->connectToHost(m_address, m_port);
      return;
    case QAbstractSocket::ConnectedState:
      onConnected();
      return;
    default:
      // A host that does not answer at all would hold one attempt for minutes: start over.
      if (m_attempt.isValid() && m_attempt.elapsed() > m_connectTimeoutMs)
        m_socket->abort();
      return;
  }
}

void TcpTransport::onConnected() {
  if (state() != State::Lost)
    return;  // open() waits for its own connection
  m_reconnectTimer->stop();
  m_bytesInAtConnect = bytesIn();
  setState(State::Open);
}

// ---- listener: one client at a time ---------------------------------------------------------

void TcpTransport::onNewConnection() {
  while (QTcpSocket* socket = m_server->nextPendingConnection()) {
    if (m_client) {
      // One client at a time: the link is one ground station's, as a serial line is. A second
      // one is closed at once (its link goes Lost and retries until the first one has left).
      ++m_refusedClients;
      const QString peer = peerOf(*socket);
      const QString host = socket->peerAddress().toString();
      socket->abort();
      socket->deleteLater();
      if (!m_refusedHosts.contains(host)) {
        m_refusedHosts.insert(host);
        emit errorOccurred(QStringLiteral("%1: refused a second client %2 (serving %3; one client "
                                          "at a time)")
                               .arg(description(), peer, m_clientName));
      }
      continue;
    }
    m_client = socket;
    m_clientName = peerOf(*socket);
    m_refusedHosts.clear();
    connect(socket, &QTcpSocket::readyRead, this, [this, socket] { onReadyRead(socket); });
    connect(socket, &QTcpSocket::disconnected, this, &TcpTransport::onClientGone);
    emit clientConnected(m_clientName);
    // Bytes may have come with the connection, before readyRead was connected.
    if (socket->bytesAvailable() > 0)
      onReadyRead(socket);
  }
}

void TcpTransport::onClientGone() {
  if (m_client != sender())
    return;
  const QString peer = m_clientName;
  dropClient();
  emit clientDisconnected(peer);
}

void TcpTransport::dropClient() {
  if (!m_client)
    return;
  QTcpSocket* client = m_client;
  m_client = nullptr;
  m_clientName.clear();
  client->disconnect(this);
  client->abort();
  client->deleteLater();  // this may run inside the socket's own signal
}

}  // namespace bd
