// SPDX-License-Identifier: MIT
// LinkConfig's description for logs and messages.
#include "transport/link_config.h"

namespace bd {

std::optional<HostPort> parseHostPort(const QString& text) {
  const qsizetype colon = text.lastIndexOf(':');
  bool ok = false;
  const uint port = colon > 0 ? text.mid(colon + 1).toUInt(&ok) : 0;
  if (!ok || port == 0 || port > 65535)
    return std::nullopt;
  return HostPort{text.left(colon), static_cast<quint16>(port)};
}

QString describe(const LinkConfig& config) {
  switch (config.kind) {
    case LinkConfig::Kind::Serial:
      break;
    case LinkConfig::Kind::Udp:
      return QStringLiteral("udp %1:%2").arg(config.host).arg(config.port);
    case LinkConfig::Kind::Tcp:
      return QStringLiteral("tcp %1:%2").arg(config.host).arg(config.port);
  }
  return QStringLiteral("serial %1 @ %2").arg(config.device).arg(config.baud);
}

}  // namespace bd
