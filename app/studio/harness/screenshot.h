// SPDX-License-Identifier: MIT
// bulldozer-studio --screenshot: the window (or with --dock/--tab/--step a dock or one of its
// views) once the plan is shown, optionally after driving the robot named by --connect.
#pragma once

#include <QString>
#include <optional>

#include "transport/link_config.h"

namespace bd {

class MainWindow;

// The screenshot's options as the command line gave them (an option not given is nullopt).
struct ScreenshotRequest {
  QString out;   // --screenshot
  QString size;  // --size WIDTHxHEIGHT (1400x900 when not a size)
  std::optional<QString> dock, tab, step;
  std::optional<QString> animation, steps, fps;  // --export-animation FILE, --steps, --fps
  std::optional<LinkConfig> link;  // --connect: drive the robot before the grab
};

// Takes the screenshot (or with `animation` writes the animation instead): 0, 1 for bad options
// or a failed grab, 2 when --connect's robot did not drive (the frame is written all the same).
int takeScreenshot(MainWindow& window, const ScreenshotRequest& request);

}  // namespace bd
