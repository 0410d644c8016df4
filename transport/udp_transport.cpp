// SPDX-License-Identifier: MIT
// UdpTransport: a QUdpSocket bound as MAVLink's listener (bound to its first sender, or to the
// peer its caller names) or as a sender from an ephemeral port.
#include "transport/udp_transport.h"

#include <QNetworkDatagram>
#include <QNetworkProxy>

#include "transport/resolve_host.h"

namespace bd {
namespace {

QString endpoint(const QHostAddress& address, quint16 port) {
  return QStringLiteral("%1:%2").arg(address.toString()).arg(port);
}

}  // namespace

UdpTransport::UdpTransport(Role role, QString host, quint16 port, QObject* parent)
    : Transport(parent),
      m_role(role),
      m_host(std::move(host)),
      m_port(port),
      m_socket(new QUdpSocket(this)) {
  // A robot's link goes straight to it, never through a system proxy (without this Qt asks
  // libproxy for one on bind, on a thread of its own).
  m_socket->setProxy(QNetworkProxy::NoProxy);
  connect(m_socket, &QUdpSocket::readyRead, this, &UdpTransport::onReadyRead);
}

UdpTransport::~UdpTransport() {
  close();
}

bool UdpTransport::open() {
  if (state() == State::Open)
    return true;
  const QHostAddress address = resolveHost(m_host);
  if (address.isNull()) {
    emit errorOccurred(QStringLiteral("udp: cannot resolve host '%1'").arg(m_host));
    return false;
  }
  const bool bound = m_role == Role::Listen ? m_socket->bind(address, m_port)
                                            : m_socket->bind(QHostAddress::AnyIPv4, 0);
  if (!bound) {
    emit errorOccurred(QStringLiteral("%1: %2").arg(description(), m_socket->errorString()));
    return false;
  }
  if (m_role == Role::Send) {
    m_peer = address;
    m_peerPort = m_port;
  }
  setState(State::Open);
  return true;
}

void UdpTransport::close() {
  m_socket->close();
  if (m_role == Role::Listen)
    unbindPeer();
  setState(State::Closed);
}

bool UdpTransport::canWrite() const {
  return state() == State::Open && m_peerPort != 0;
}

bool UdpTransport::write(const QByteArray& bytes) {
  if (!canWrite()) {
    emit errorOccurred(QStringLiteral("%1: %2").arg(
        description(), state() == State::Open ? QStringLiteral("no peer has spoken yet")
                                              : QStringLiteral("not open")));
    return false;
  }
  const qint64 written = m_socket->writeDatagram(bytes, m_peer, m_peerPort);
  if (written > 0)
    countOut(written);
  return written == bytes.size();
}

QString UdpTransport::description() const {
  // A listener on port 0 names the port the system chose, once bound.
  const bool bound = m_role == Role::Listen && m_socket->state() == QAbstractSocket::BoundState;
  return QStringLiteral("udp %1 %2:%3")
      .arg(m_role == Role::Listen ? QStringLiteral("listen") : QStringLiteral("send"), m_host)
      .arg(bound ? m_socket->localPort() : m_port);
}

quint16 UdpTransport::localPort() const {
  return m_socket->localPort();
}

void UdpTransport::bindPeer(const QHostAddress& address, quint16 port) {
  if (m_role != Role::Listen)
    return;
  m_peer = address;
  m_peerPort = port;
  m_reportedSenders.clear();
}

void UdpTransport::unbindPeer() {
  if (m_role != Role::Listen)
    return;
  m_peer.clear();
  m_peerPort = 0;
  m_reportedSenders.clear();
}

bool UdpTransport::accept(const QHostAddress& address, quint16 port) {
  if (m_peerPort == 0) {
    if (m_binding == PeerBinding::FirstSender)
      bindPeer(address, port);
    return true;  // Manual: everyone is heard until the caller binds
  }
  if (address.isEqual(m_peer) && port == m_peerPort)
    return true;
  ++m_ignoredDatagrams;
  const QString sender = endpoint(address, port);
  if (!m_reportedSenders.contains(sender)) {
    m_reportedSenders.insert(sender);
    emit senderIgnored(QStringLiteral("%1: ignoring datagrams from %2 (bound to %3)")
                           .arg(description(), sender, endpoint(m_peer, m_peerPort)));
  }
  return false;
}

void UdpTransport::onReadyRead() {
  while (m_socket->hasPendingDatagrams()) {
    const QNetworkDatagram datagram = m_socket->receiveDatagram();
    if (!datagram.isValid())
      continue;  // e.g. an ICMP "port unreachable" surfacing on Linux; not fatal for UDP
    const QHostAddress sender = datagram.senderAddress();
    const auto senderPort = static_cast<quint16>(datagram.senderPort());
    if (m_role == Role::Listen && !accept(sender, senderPort))
      continue;
    m_lastSender = sender;
    m_lastSenderPort = senderPort;
    const QByteArray bytes = datagram.data();
    countIn(bytes.size());
    if (bytes.isEmpty())
      continue;
    emit datagramReceived(bytes, sender, senderPort);
    emit bytesReceived(bytes);
  }
}

}  // namespace bd
