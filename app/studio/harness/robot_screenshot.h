// SPDX-License-Identifier: MIT
// bulldozer-studio --connect: the link named on the command line, and the screenshot of the Robot
// panel driving a robot (connect, send the planned path, start, let it drive a few seconds).
#pragma once

#include <QString>

#include "transport/link_config.h"
#include "widgets/common/prompter.h"

namespace bd {

class MainWindow;

// "udp:HOST:PORT", "tcp:HOST:PORT" or "serial:DEVICE[@BAUD]"; false with `error` set for anything
// else.
bool parseConnectOption(const QString& text, LinkConfig* config, QString* error);

// Connects the window's Robot panel, waits (bounded) until the robot is online, sends the shown
// plan's path, starts the mission and lets it drive for `driveMs`. Prints what went wrong to
// stderr; false when the robot did not come online or did not accept the path.
bool driveRobotForScreenshot(MainWindow& window, const LinkConfig& config, int driveMs);

// For screenshots: a warning before sending is printed and answered "go ahead" (no dialog).
class ScreenshotPrompter : public MessageBoxPrompter {
 public:
  bool askProceed(QWidget* parent, const QString& title, const QString& text,
                  const QString& proceed) override;
  // One line on stderr: a screenshot never waits on a dialog.
  void showError(QWidget* parent, const QString& title, const QString& text) override;
};

}  // namespace bd
