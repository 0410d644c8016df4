// SPDX-License-Identifier: MIT
// `bulldozer-studio --measure-strokes <seconds> FILE` (issue #13): how fast a brush stroke paints
// and repaints at 100% zoom, through the real path (mouse event, brush tool, undo command, document
// signal, canvas repaint), and how long FILE took to open and to show; printed on stdout. A
// measurement, never a test.
#pragma once

namespace bd {

class MainWindow;

// `openMs`: what opening FILE took (measured by the caller around MainWindow::openFile).
int measureStrokes(MainWindow& window, double seconds, double openMs);

}  // namespace bd
