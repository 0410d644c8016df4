// SPDX-License-Identifier: MIT
// The byte pipe under the MAVLink link: an abstract QObject that opens, closes, writes, counts the
// bytes both ways and reports what arrives and what goes wrong (serial, UDP and TCP implement it).
#pragma once

#include <QByteArray>
#include <QObject>
#include <QString>
#include <memory>

#include "transport/link_config.h"

namespace bd {

class Transport : public QObject {
  Q_OBJECT
 public:
  // Lost: the device vanished (a USB cable pulled, a TCP peer closed the connection); a transport
  // that can reconnect keeps trying and goes back to Open by itself. close() always ends in Closed.
  enum class State { Closed, Open, Lost };
  Q_ENUM(State)

  explicit Transport(QObject* parent = nullptr);
  ~Transport() override;

  // true when open; false with errorOccurred(message) saying why (state stays Closed).
  virtual bool open() = 0;
  virtual void close() = 0;
  // Queues the bytes for sending; false (and errorOccurred) when the transport is not open, or
  // open with nobody to send to (see canWrite).
  virtual bool write(const QByteArray& bytes) = 0;
  // true when write() would send now: open and, for a listening side, with a peer to send to (a
  // UDP listener before any datagram came, a TCP listener with no client: false). Callers that
  // send on a timer ask this first, so that "nobody there yet" is not an error every tick.
  virtual bool canWrite() const { return m_state == State::Open; }
  // "serial /dev/ttyUSB0 @ 115200", "udp listen 127.0.0.1:14550", "tcp 127.0.0.1:5760", for logs.
  virtual QString description() const = 0;

  State state() const { return m_state; }
  qint64 bytesIn() const { return m_bytesIn; }
  qint64 bytesOut() const { return m_bytesOut; }

 signals:
  void bytesReceived(const QByteArray& bytes);
  void stateChanged(bd::Transport::State state);
  void errorOccurred(const QString& message);

 protected:
  void setState(State state);  // emits stateChanged on a change
  void countIn(qint64 n) { m_bytesIn += n; }
  void countOut(qint64 n) { m_bytesOut += n; }

 private:
  State m_state = State::Closed;
  qint64 m_bytesIn = 0;
  qint64 m_bytesOut = 0;
};

const char* stateName(Transport::State state);  // "Closed", "Open", "Lost"

// For `config`, not yet open: a SerialTransport, a UdpTransport (Role::Listen) or a TcpTransport
// (Role::Client): the workstation's side of each.
std::unique_ptr<Transport> makeTransport(const LinkConfig& config, QObject* parent = nullptr);

}  // namespace bd
