// SPDX-License-Identifier: MIT
#include "app/studio/harness/recovery_hooks.h"

#include <QStringList>
#include <cstdio>

#include "widgets/document/map_document.h"
#include "widgets/mainwindow/main_window.h"

namespace bd {

bool RecoveryPrompter::askRestoreRecovery(QWidget*, const QString& when, const QString& original) {
  m_offered = true;
  std::printf("offered: the work on %s autosaved at %s\n",
              qPrintable(original.isEmpty() ? QStringLiteral("an unsaved map") : original),
              qPrintable(when));
  std::fflush(stdout);
  return true;
}

void RecoveryPrompter::showError(QWidget*, const QString& title, const QString& text) {
  std::fprintf(stderr, "bulldozer-studio: %s: %s\n", qPrintable(title),
               qPrintable(QString(text).replace('\n', ' ')));
}

bool paintObstacle(MainWindow& window, const QString& colRow) {
  const QStringList parts = colRow.split(',');
  bool okCol = false, okRow = false;
  const int col = parts.value(0).trimmed().toInt(&okCol);
  const int row = parts.value(1).trimmed().toInt(&okRow);
  MapDocument* document = window.document();
  if (parts.size() != 2 || !okCol || !okRow || !document->map().inBounds(col, row)) {
    std::fprintf(stderr, "bulldozer-studio: --paint-obstacle: '%s' is not COL,ROW inside the map\n",
                 qPrintable(colRow));
    return false;
  }
  document->paintCells({Cell{col, row}}, CellState::Occupied, document->beginStroke());
  return true;
}

int restoreRecoveryTo(MainWindow& window, const RecoveryPrompter& prompter, const QString& file) {
  if (!window.offerRecovery()) {
    if (!prompter.offered()) {
      std::fprintf(stderr, "bulldozer-studio: --restore-recovery-to: no recovery file in %s\n",
                   qPrintable(window.recoveryFile()));
      return 3;
    }
    return 1;  // offered, but it could not be restored (the error went to stderr)
  }
  if (!window.saveTo(file))
    return 1;
  window.clearRecovery();
  std::printf("restored and saved to %s\n", qPrintable(file));
  return 0;
}

}  // namespace bd
