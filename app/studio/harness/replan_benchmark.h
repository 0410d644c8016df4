// SPDX-License-Identifier: MIT
// `bulldozer-studio --measure-replans FILE`: how many live re-plans per second the window shows
// while the goal is dragged, measured through the real path (document signal, worker thread,
// result signal), printed on stdout. A measurement, never a test.
#pragma once

namespace bd {

class MainWindow;

int measureReplans(MainWindow& window, double seconds);

}  // namespace bd
