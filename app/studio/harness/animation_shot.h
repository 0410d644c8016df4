// SPDX-License-Identifier: MIT
// `bulldozer-studio FILE --export-animation out.gif|out.mp4 --dock fill [--tab NAME]
// [--steps A..B] [--fps N]`: the Fill dock's view at each step, written as an animation
// (widgets/fieldview/animation_export.h) once the plan is shown.
#pragma once

#include <QString>

#include "app/studio/harness/screenshot.h"
#include "widgets/fieldview/animation_export.h"

namespace bd {

class MainWindow;

// Reads --export-animation, --dock, --tab, --steps and --fps before anything is planned; false
// with one line in *error for a bad value (the step range's end is checked after the plan).
bool parseAnimationShot(const ScreenshotRequest& request, AnimationRequest* out, QString* error);

// After the plan: waits for the Fill dock's fill and writes the animation. 0 on success (one
// line on stdout), else 1 with one line on stderr.
int exportDockAnimation(MainWindow& window, const AnimationRequest& request);

}  // namespace bd
