// SPDX-License-Identifier: MIT
// Which link to open: a serial device at a baud rate, a UDP endpoint or a TCP server (value type,
// queued across threads).
#pragma once

#include <QMetaType>
#include <QString>
#include <optional>

namespace bd {

struct LinkConfig {
  enum class Kind { Serial, Udp, Tcp };
  Kind kind = Kind::Serial;
  QString device;  // serial: "/dev/ttyUSB0", or a pseudo-terminal's slave path
  int baud = 115200;
  // UDP, as MAVLink's usual pair: the workstation (send, studio) LISTENS on host:port and replies
  // to the first peer that spoke; the vehicle (robot sim) SENDS to host:port from an ephemeral
  // port. TCP: the workstation CONNECTS to host:port, where the vehicle listens (ArduPilot SITL's
  // first port is 127.0.0.1:5760, `bulldozer-robot-sim --tcp-listen`).
  QString host = QStringLiteral("127.0.0.1");
  quint16 port = 14550;

  friend bool operator==(const LinkConfig&, const LinkConfig&) = default;
};

// "HOST:PORT" (the last colon splits; port 1..65535): nullopt for anything else. The callers
// word the error for their option or field.
struct HostPort {
  QString host;
  quint16 port = 0;
};
std::optional<HostPort> parseHostPort(const QString& text);

// "serial /dev/ttyUSB0 @ 115200", "udp 127.0.0.1:14550" or "tcp 127.0.0.1:5760", for logs and
// messages.
QString describe(const LinkConfig& config);

}  // namespace bd

Q_DECLARE_METATYPE(bd::LinkConfig)
