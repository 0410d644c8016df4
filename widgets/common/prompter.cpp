// SPDX-License-Identifier: MIT
#include "widgets/common/prompter.h"

#include <QCoreApplication>
#include <QMessageBox>
#include <QPushButton>

namespace bd {

Prompter::SaveChoice MessageBoxPrompter::askSaveChanges(QWidget* parent,
                                                        const QString& documentName) {
  const auto answer = QMessageBox::question(
      parent, QCoreApplication::translate("Prompter", "Unsaved Changes"),
      QCoreApplication::translate("Prompter", "Save the changes to %1?").arg(documentName),
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  if (answer == QMessageBox::Save)
    return SaveChoice::Save;
  if (answer == QMessageBox::Discard)
    return SaveChoice::Discard;
  return SaveChoice::Cancel;
}

bool MessageBoxPrompter::askRestoreRecovery(QWidget* parent, const QString& when,
                                            const QString& original) {
  const QString what =
      original.isEmpty() ? QCoreApplication::translate("Prompter", "an unsaved map") : original;
  return QMessageBox::question(
             parent, QCoreApplication::translate("Prompter", "Restore Unsaved Work"),
             QCoreApplication::translate(
                 "Prompter",
                 "Bulldozer Studio did not close cleanly. Restore the work on %1 "
                 "autosaved at %2?")
                 .arg(what, when),
             QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes) == QMessageBox::Yes;
}

void MessageBoxPrompter::showError(QWidget* parent, const QString& title, const QString& text) {
  QMessageBox::warning(parent, title, text);
}

bool MessageBoxPrompter::askProceed(QWidget* parent, const QString& title, const QString& text,
                                    const QString& proceed) {
  QMessageBox box(QMessageBox::Warning, title, text, QMessageBox::Cancel, parent);
  QPushButton* go = box.addButton(proceed, QMessageBox::AcceptRole);
  box.setDefaultButton(QMessageBox::Cancel);
  box.exec();
  return box.clickedButton() == go;
}

Prompter::RestartChoice MessageBoxPrompter::askRestart(QWidget* parent, const QString& question,
                                                       bool canResume) {
  QMessageBox box(QMessageBox::Question, QCoreApplication::translate("Prompter", "Start the Robot Again"), question,
                  QMessageBox::Cancel, parent);
  QPushButton* resume =
      canResume ? box.addButton(QCoreApplication::translate("Prompter", "Resume"), QMessageBox::AcceptRole) : nullptr;
  QPushButton* replan = box.addButton(QCoreApplication::translate("Prompter", "Re-plan From Here"), QMessageBox::AcceptRole);
  QPushButton* restart =
      box.addButton(QCoreApplication::translate("Prompter", "From Waypoint 1"), QMessageBox::DestructiveRole);
  box.setDefaultButton(QMessageBox::Cancel);
  box.exec();
  if (resume && box.clickedButton() == resume)
    return RestartChoice::Resume;
  if (box.clickedButton() == replan)
    return RestartChoice::Replan;
  if (box.clickedButton() == restart)
    return RestartChoice::Restart;
  return RestartChoice::Cancel;
}

}  // namespace bd
