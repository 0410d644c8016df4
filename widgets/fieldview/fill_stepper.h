// SPDX-License-Identifier: MIT
// Controls to walk a fill's trace and then the path's construction: first / back / play-pause /
// forward / last, a slider and a speed, with a line that says what happened ("Step 3 of 12: block
// 56 raised 40.4 -> 997.5", "Descent 2 of 9: block 45 (40.6) -> block 35 ..."). Steps 0..N are
// the fill's (TraceCursor), steps N+1.. the construction's (constructionSteps of the record, when
// the plan recorded one). Views follow it through stepChanged().
#pragma once

#include <QWidget>
#include <optional>
#include <vector>

#include "planner/fill/fill.h"
#include "planner/bulldozer/construction_steps.h"
#include "widgets/fieldview/fill_scene.h"
#include "widgets/fieldview/trace_step_text.h"
#include "widgets/common/retranslator.h"

class QLabel;
class QSlider;
class QSpinBox;
class QTimer;
class QToolButton;

namespace bd {

class FillStepper : public QWidget {
  Q_OBJECT

 public:
  explicit FillStepper(QWidget* parent = nullptr);

  // The block values before the fill (index id - 1) and the fill's trace; goes to step 0 (before
  // the fill), where a lesson starts (#26: it opened at the last step).
  // `layout` names the block of a raised node that is a part of a block cut by a wall.
  // `construction` (optional) adds the path construction's steps after the fill's.
  void setTrace(const std::vector<double>& initialValues, const FillResult& fill,
                const BlockLayout& layout = {},
                const std::optional<ConstructionRecord>& construction = std::nullopt);

  int step() const { return m_step; }
  int stepCount() const { return fillStepCount() + static_cast<int>(m_steps.size()); }
  int fillStepCount() const { return m_cursor.stepCount(); }
  // The construction step shown (nullopt during the fill's steps).
  std::optional<ConstructionStep> constructionStep() const;
  const std::optional<ConstructionRecord>& construction() const { return m_construction; }
  const TraceCursor& cursor() const { return m_cursor; }
  // The block values after fill events 1..min(step(), fillStepCount()).
  const std::vector<double>& values() const { return m_cursor.values(); }
  QString text() const;
  bool isPlaying() const;
  // Steps per second while playing.
  int speed() const;
  void setSpeed(int stepsPerSecond);

 public slots:
  void setStep(int k);
  void first() { setStep(0); }
  void back() { setStep(step() - 1); }
  void forward() { setStep(step() + 1); }
  void last() { setStep(stepCount()); }
  void play();
  void pause();
  void togglePlay();
  // The phases (PgUp / PgDown): step 0, the filled field (the fill's last step), the first step
  // of each construction stage (descent, searches, detours, shortcuts) and the last step.
  void nextPhase();
  void previousPhase();
  // The steps of one block (Ctrl+Left / Ctrl+Right): a search's rounds, a block raised in a row;
  // jumps to the first step of the next (previous) block.
  void nextBlock();
  void previousBlock();
  // The steps nextPhase() stops at, ascending.
  const std::vector<int>& phaseStops() const { return m_phaseStops; }
  // Handles the stepper's keys (arrows, Home, End, PgUp, PgDown, Ctrl+arrows, Space) for whoever
  // has the focus: the stepper itself, or the dock's views (FillExplorer); false for another key.
  bool handleKey(int key, Qt::KeyboardModifiers modifiers);

 signals:
  void stepChanged(int k);

 protected:
  void keyPressEvent(QKeyEvent* event) override;

 protected:
  void changeEvent(QEvent* event) override;

 private:
  Retranslator m_texts;  // the texts that follow the language
  void refresh();
  // What the steps of one block share: the node raised, or the construction step's stage and
  // item; -1 at step 0.
  long long blockKeyOf(int k) const;

  TraceCursor m_cursor;
  std::vector<int> m_phaseStops;
  int m_step = 0;
  std::optional<ConstructionRecord> m_construction;
  std::vector<ConstructionStep> m_steps;
  BlockLayout m_layout;
  std::optional<FillCycle> m_cycle;  // the literal ramp's, shown at the last step
  QToolButton* m_first = nullptr;
  QToolButton* m_back = nullptr;
  QToolButton* m_play = nullptr;
  QToolButton* m_forward = nullptr;
  QToolButton* m_last = nullptr;
  QToolButton* m_previousPhase = nullptr;
  QToolButton* m_nextPhase = nullptr;
  QSlider* m_slider = nullptr;
  QSpinBox* m_speed = nullptr;
  QLabel* m_label = nullptr;
  QTimer* m_timer = nullptr;
};

}  // namespace bd
