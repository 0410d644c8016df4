// SPDX-License-Identifier: MIT
// LinkConfig's description for logs and messages.
#include "transport/link_config.h"

namespace bd {

QString describe(const LinkConfig& config) {
  if (config.kind == LinkConfig::Kind::Udp)
    return QStringLiteral("udp %1:%2").arg(config.host).arg(config.port);
  return QStringLiteral("serial %1 @ %2").arg(config.device).arg(config.baud);
}

}  // namespace bd
