// SPDX-License-Identifier: MIT
// `bulldozer send`: uploads a path to a robot as a MAVLink mission over a serial port, UDP or
// TCP, with a progress bar; exit 0 only when the vehicle accepted the whole mission.
#pragma once

#include <QStringList>

namespace bd::cli {

int runSend(const QStringList& arguments);

}  // namespace bd::cli
