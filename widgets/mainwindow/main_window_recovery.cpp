// SPDX-License-Identifier: MIT
// MainWindow: autosave and recovery: the document is written to a recovery file while it has
// unsaved edits, and offered back after a crash.
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>
#include <QStandardPaths>
#include <QStatusBar>
#include <QUndoStack>

#include "widgets/document/document_files.h"
#include "widgets/document/map_document.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/common/prompter.h"

namespace bd {

QString MainWindow::recoveryFile() const {
  QString dir = m_options.recoveryDir;
  if (dir.isEmpty())
    dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
  return QDir(dir).filePath(QStringLiteral("recovery.yaml"));
}

namespace {

QString originFile(const QString& recovery) {
  return recovery + QStringLiteral(".origin");
}

void removeRecovery(const QString& recovery) {
  const QFileInfo info(recovery);
  const QString stem = info.absolutePath() + '/' + info.completeBaseName();
  QFile::remove(recovery);
  QFile::remove(originFile(recovery));
  QFile::remove(stem + QStringLiteral("_map.yaml"));
  QFile::remove(stem + QStringLiteral("_map.pgm"));
}

}  // namespace

bool MainWindow::writeRecoveryFile() {
  const QString file = recoveryFile();
  QDir().mkpath(QFileInfo(file).absolutePath());
  try {
    saveDocumentFile(*m_document, file);
  } catch (const std::exception& e) {
    statusBar()->showMessage(tr("Autosave failed: %1").arg(QString::fromUtf8(e.what())), 8000);
    return false;
  }
  QSaveFile origin(originFile(file));
  if (origin.open(QIODevice::WriteOnly)) {
    origin.write(
        (m_document->filePath() + '\n' + (m_isScenario ? "scenario" : "map") + '\n').toUtf8());
    origin.commit();
  }
  m_autosavedIndex = m_document->undoStack()->index();
  return true;
}

void MainWindow::clearRecovery() {
  removeRecovery(recoveryFile());
}

void MainWindow::autosave() {
  if (m_document->isModified() && m_document->undoStack()->index() != m_autosavedIndex)
    writeRecoveryFile();
}

bool MainWindow::offerRecovery() {
  const QString file = recoveryFile();
  if (!QFileInfo::exists(file))
    return false;
  QString original;
  bool originalIsScenario = false;
  QFile origin(originFile(file));
  if (origin.open(QIODevice::ReadOnly)) {
    const QStringList lines = QString::fromUtf8(origin.readAll()).split('\n');
    original = lines.value(0);
    originalIsScenario = lines.value(1) == QLatin1String("scenario");
  }
  const QString when = QFileInfo(file).lastModified().toString(QStringLiteral("yyyy-MM-dd HH:mm"));
  if (!m_prompter->askRestoreRecovery(this, when, original)) {
    removeRecovery(file);
    return false;
  }
  MapDocument scratch;
  try {
    openDocumentFile(scratch, file, m_document->plannerName());
  } catch (const std::exception& e) {
    error(tr("Cannot Restore"),
          tr("Cannot restore %1:\n%2")
              .arg(QDir::toNativeSeparators(file), QString::fromUtf8(e.what())));
    return false;
  }
  m_document->load(scratch.map(), scratch.start(), scratch.goal(), scratch.plannerName(),
                   scratch.parameters(), original);
  m_document->undoStack()->resetClean();  // restored work is unsaved work
  m_isScenario = originalIsScenario;
  emit m_document->modifiedChanged(true);
  statusBar()->showMessage(tr("Restored the autosaved work; save it to keep it."), 8000);
  return true;
}

}  // namespace bd
