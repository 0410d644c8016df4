// SPDX-License-Identifier: MIT
// `bulldozer key new FILE`: makes a MAVLink 2 signing key file (planner/link/signing.h,
// writeNewKeyFile: 32 random bytes as 64 hex digits, mode 0600, never over an existing file). The
// key is not printed.
#pragma once

#include <QStringList>

namespace bd::cli {

int runKey(const QStringList& arguments);

}  // namespace bd::cli
