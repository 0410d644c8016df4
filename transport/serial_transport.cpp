// SPDX-License-Identifier: MIT
// SerialTransport: QSerialPort at 8N1 without flow control; a vanished device (resource, read or
// write error) becomes Lost, and a 500 ms poll reopens the port once the device path exists again.
#include "transport/serial_transport.h"

#include <QFileInfo>
#include <QSerialPortInfo>
#include <algorithm>

namespace bd {

QList<SerialPortEntry> listAvailablePorts() {
  QList<SerialPortEntry> ports;
  for (const QSerialPortInfo& info : QSerialPortInfo::availablePorts()) {
    QString description = info.description();
    if (!info.manufacturer().isEmpty())
      description += QStringLiteral(" (%1)").arg(info.manufacturer());
    ports.append({info.portName(), info.systemLocation(), description.trimmed()});
  }
  std::sort(ports.begin(), ports.end(),
            [](const SerialPortEntry& a, const SerialPortEntry& b) { return a.path < b.path; });
  return ports;
}

SerialTransport::SerialTransport(QString device, int baud, QObject* parent)
    : Transport(parent), m_device(std::move(device)), m_baud(baud), m_port(new QSerialPort(this)),
      m_reconnectTimer(new QTimer(this)) {
  m_reconnectTimer->setInterval(500);
  connect(m_reconnectTimer, &QTimer::timeout, this, &SerialTransport::tryReconnect);
  connect(m_port, &QSerialPort::readyRead, this, &SerialTransport::onReadyRead);
  connect(m_port, &QSerialPort::errorOccurred, this, &SerialTransport::onError);
}

SerialTransport::~SerialTransport() { close(); }

bool SerialTransport::open() {
  if (state() == State::Open)
    return true;
  if (!openPort()) {
    emit errorOccurred(QStringLiteral("%1: %2").arg(m_device, m_port->errorString()));
    return false;
  }
  setState(State::Open);
  return true;
}

bool SerialTransport::openPort() {
  m_port->setPortName(m_device);
  if (!m_port->open(QIODevice::ReadWrite))
    return false;
  const bool configured = m_port->setBaudRate(m_baud) &&
                          m_port->setDataBits(QSerialPort::Data8) &&
                          m_port->setParity(QSerialPort::NoParity) &&
                          m_port->setStopBits(QSerialPort::OneStop) &&
                          m_port->setFlowControl(QSerialPort::NoFlowControl);
  if (!configured) {
    m_port->close();
    return false;
  }
  return true;
}

void SerialTransport::close() {
  m_reconnectTimer->stop();
  if (m_port->isOpen())
    m_port->close();
  setState(State::Closed);
}

bool SerialTransport::write(const QByteArray& bytes) {
  if (state() != State::Open) {
    emit errorOccurred(QStringLiteral("%1: not open").arg(m_device));
    return false;
  }
  const qint64 written = m_port->write(bytes);
  if (written > 0)
    countOut(written);
  return written == bytes.size();
}

QString SerialTransport::description() const {
  return QStringLiteral("serial %1 @ %2").arg(m_device).arg(m_baud);
}

void SerialTransport::setBaud(int baud) {
  m_baud = baud;
  if (m_port->isOpen())
    m_port->setBaudRate(baud);
}

void SerialTransport::setReconnectInterval(int ms) { m_reconnectTimer->setInterval(ms); }

void SerialTransport::onReadyRead() {
  const QByteArray bytes = m_port->readAll();
  if (bytes.isEmpty())
    return;
  countIn(bytes.size());
  emit bytesReceived(bytes);
}

void SerialTransport::onError(QSerialPort::SerialPortError error) {
  // A pulled USB adapter shows as a resource error (EIO/ENXIO); a hung-up pseudo-terminal reads
  // end-of-file, which QSerialPort reports as a read error. Both mean the device is gone.
  const bool vanished = error == QSerialPort::ResourceError || error == QSerialPort::ReadError ||
                        error == QSerialPort::WriteError;
  if (!vanished || state() != State::Open)
    return;
  const QString why = m_port->errorString();
  // Closing the port inside its own error signal is not safe: finish it from the event loop.
  QMetaObject::invokeMethod(this, [this, why] { lose(why); }, Qt::QueuedConnection);
}

void SerialTransport::lose(const QString& why) {
  if (state() != State::Open)
    return;
  m_port->close();
  m_port->clearError();
  emit errorOccurred(QStringLiteral("%1: device lost (%2)").arg(m_device, why));
  setState(State::Lost);
  m_reconnectTimer->start();
}

void SerialTransport::tryReconnect() {
  if (state() != State::Lost) {
    m_reconnectTimer->stop();
    return;
  }
  if (!QFileInfo::exists(m_device) || !openPort()) {
    m_port->clearError();
    return;
  }
  m_reconnectTimer->stop();
  setState(State::Open);
}

}  // namespace bd
