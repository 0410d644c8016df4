// SPDX-License-Identifier: MIT
// `bulldozer send`: uploads a path to a robot as a MAVLink mission over a serial port, UDP or
// TCP, with a progress bar; exit 0 only when the vehicle accepted the whole mission.
#pragma once

#include <QStringList>

namespace bd::cli {

int runSend(const QStringList& arguments);
// `bulldozer key provision`: SETUP_SIGNING to the vehicle over a trusted link (send's link
// options), checked by a heartbeat signed with the new key.
int runKeyProvision(const QStringList& arguments);

}  // namespace bd::cli
