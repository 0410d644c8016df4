// SPDX-License-Identifier: MIT
// bulldozer-studio --screenshot out.png --dock compare FILE: the Compare dock with its default
// planners run to completion on FILE, for the paper's point robot, before the frame is grabbed.
#pragma once

namespace bd {

class MainWindow;

// Chooses the point robot (the paper's; one undoable edit), runs the Compare dock's ticked planners
// and waits (at most `timeoutMs`) until they are done. Prints what went wrong to stderr; false when
// the dock is missing, the run could not start or it did not finish in time.
bool runCompareForScreenshot(MainWindow& window, int timeoutMs = 120000);

}  // namespace bd
