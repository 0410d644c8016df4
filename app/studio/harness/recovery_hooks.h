// SPDX-License-Identifier: MIT
// Command-line hooks around autosave and recovery, for scripts and for the test that kills a real
// bulldozer-studio (tests/app/studio/recovery_test.cpp):
//   --autosave-seconds N          autosave every N seconds instead of every minute
//   --paint-obstacle COL,ROW      after opening, paint that pixel as an obstacle (one undo step,
//                                 as the Brush does), so there is unsaved work to autosave
//   --restore-recovery-to FILE    do what the next start offers: restore the recovery file a
//                                 crash left, save it to FILE (a scenario) and exit; prints one
//                                 line saying what was offered; exit 3 when there is nothing
#pragma once

#include <QString>

#include "widgets/common/prompter.h"

namespace bd {

class MainWindow;

// Answers yes to the recovery question and prints it ("offered: the work on ... autosaved at
// ..."); an error goes to stderr as one line. Never shows a dialog.
class RecoveryPrompter : public MessageBoxPrompter {
 public:
  bool askRestoreRecovery(QWidget* parent, const QString& when, const QString& original) override;
  void showError(QWidget* parent, const QString& title, const QString& text) override;
  bool offered() const { return m_offered; }

 private:
  bool m_offered = false;
};

// --paint-obstacle: false (and one line on stderr) for a malformed or outside pixel.
bool paintObstacle(MainWindow& window, const QString& colRow);

// --restore-recovery-to: 0 restored and saved, 1 the restore or the save failed, 3 nothing to
// restore.
int restoreRecoveryTo(MainWindow& window, const RecoveryPrompter& prompter, const QString& file);

}  // namespace bd
