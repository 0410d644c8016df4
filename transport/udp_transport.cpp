// SPDX-License-Identifier: MIT
// UdpTransport: a QUdpSocket bound as MAVLink's listener (replies to the last sender) or as a
// sender from an ephemeral port.
#include "transport/udp_transport.h"

#include <QHostInfo>
#include <QNetworkDatagram>
#include <QNetworkProxy>

namespace bd {
namespace {

QHostAddress resolveHost(const QString& host) {
  QHostAddress address(host);
  if (!address.isNull())
    return address;
  if (host.compare(QStringLiteral("localhost"), Qt::CaseInsensitive) == 0)
    return QHostAddress(QHostAddress::LocalHost);
  for (const QHostAddress& candidate : QHostInfo::fromName(host).addresses()) {
    if (candidate.protocol() == QAbstractSocket::IPv4Protocol)
      return candidate;
  }
  return {};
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
    m_peerPort = 0;
  setState(State::Closed);
}

bool UdpTransport::write(const QByteArray& bytes) {
  if (state() != State::Open || m_peerPort == 0) {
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
  return QStringLiteral("udp %1 %2:%3")
      .arg(m_role == Role::Listen ? QStringLiteral("listen") : QStringLiteral("send"), m_host)
      .arg(m_port);
}

quint16 UdpTransport::localPort() const {
  return m_socket->localPort();
}

void UdpTransport::onReadyRead() {
  while (m_socket->hasPendingDatagrams()) {
    const QNetworkDatagram datagram = m_socket->receiveDatagram();
    if (!datagram.isValid())
      continue;  // e.g. an ICMP "port unreachable" surfacing on Linux; not fatal for UDP
    if (m_role == Role::Listen) {
      m_peer = datagram.senderAddress();
      m_peerPort = static_cast<quint16>(datagram.senderPort());
    }
    const QByteArray bytes = datagram.data();
    countIn(bytes.size());
    if (!bytes.isEmpty())
      emit bytesReceived(bytes);
  }
}

}  // namespace bd
