// SPDX-License-Identifier: MIT
// A link's host name to one IPv4 address (a literal, "localhost", or the first IPv4 address the
// resolver gives), shared by the UDP and TCP transports.
#pragma once

#include <QHostAddress>
#include <QString>

namespace bd {

// A null address when the name does not resolve (QHostInfo blocks while it asks the resolver).
QHostAddress resolveHost(const QString& host);

}  // namespace bd
