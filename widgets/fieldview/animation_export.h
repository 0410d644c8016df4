// SPDX-License-Identifier: MIT
// File > Export Animation and `bulldozer-studio --export-animation`: the Fill dock's view (one
// tab) at each step of a range, the stepper's caption burnt in below it, one frame per step, as
// an animated GIF or an MP4 (widgets/export/animation_writer.h). Slides of the fill's raises, the
// wolves' rounds, the detours and shortcuts.
#pragma once

#include <QImage>
#include <QString>
#include <functional>

namespace bd {

class FillExplorer;

struct AnimationRequest {
  QString file;                            // .gif or .mp4
  QString tab = QStringLiteral("blocks");  // FillExplorer::tabNames()
  int first = 0;                           // the steps first..last, both included
  int last = -1;                           // < 0: the last step
  int fps = 4;                             // frames (steps) per second, 1..50
};

struct AnimationResult {
  bool written = false;
  bool cancelled = false;
  int frames = 0;
  QString problem;  // why it was not written (empty when written or cancelled)
};

// "A..B" (0 <= A <= B) into *first and *last; false with the problem otherwise.
bool parseStepRange(const QString& text, int* first, int* last, QString* problem);
constexpr int kMaxAnimationFps = 50;  // a GIF's delay is counted in hundredths of a second

// The frame of step `step`: the tab's view as it is on screen at that step, the stepper's text
// burnt in below it. Moves the explorer to the step and the tab.
QImage animationFrame(FillExplorer& explorer, const QString& tab, int step);

// Writes the request's steps, a frame each. `progress(done, total)` after every frame; returning
// false cancels (nothing is written; an existing file stays as it was). The explorer's step and
// tab are put back afterwards.
AnimationResult exportAnimation(FillExplorer& explorer, const AnimationRequest& request,
                                const std::function<bool(int done, int total)>& progress = {});

}  // namespace bd
