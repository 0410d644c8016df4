// SPDX-License-Identifier: MIT
#include "transport/resolve_host.h"

#include <QHostInfo>

namespace bd {

QHostAddress resolveHost(const QString& host) {
  QHostAddress address(host);
  if (!address.isNull())
    return address;
  // "localhost" may resolve to ::1 first, where a simulator listening on 127.0.0.1 is not.
  if (host.compare(QStringLiteral("localhost"), Qt::CaseInsensitive) == 0)
    return QHostAddress(QHostAddress::LocalHost);
  for (const QHostAddress& candidate : QHostInfo::fromName(host).addresses()) {
    if (candidate.protocol() == QAbstractSocket::IPv4Protocol)
      return candidate;
  }
  return {};
}

}  // namespace bd
