// SPDX-License-Identifier: MIT
// `--screenshot out.png --dock NAME [--tab blocks|field2d|field3d] [--step K]`: the dock whose
// objectName is NAME + "Dock" opened for the screenshot; with --tab or --step (the Fill dock only)
// the picture is that dock's view alone at fill step K, so README's figures are reproducible.
#pragma once

#include <QString>

namespace bd {

class FillExplorer;
class MainWindow;

struct DockShot {
  QString dock;   // "fill", "tracking", ...; empty = none
  QString tab;    // empty = the dock's current tab
  int step = -1;  // < 0 = the stepper's default: step 0, before the fill
  bool viewOnly() const { return !tab.isEmpty() || step >= 0; }
};

// Reads --dock, --tab and --step (values as given, `stepSet` whether --step was given). On bad
// values returns false with one line in *error.
bool parseDockShot(const QString& dock, const QString& tab, bool stepSet, const QString& step,
                   DockShot* shot, QString* error);

// Finds and shows the dock (floating and `width` x `height` for a view-only shot), before the
// window plans. False with one line in *error when there is no such dock.
bool showDockForScreenshot(MainWindow& window, const DockShot& shot, int width, int height,
                           QString* error);

// After the plan: waits (up to 20 s) for the Fill dock to show a Bulldozer fill; null with one
// line in *error when there is none.
FillExplorer* waitForFill(MainWindow& window, QString* error);

// After the plan: waits for the dock's fill, shows the tab and the step (clamped to the stepper's
// stepCount()), and writes the dock's view to `out`. 0 on success, else 1 with a line on stderr.
int grabDockView(MainWindow& window, const DockShot& shot, const QString& out);

}  // namespace bd
