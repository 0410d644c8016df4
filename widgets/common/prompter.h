// SPDX-License-Identifier: MIT
// Every question and error the main window puts to the user goes through a Prompter, so tests can
// answer without a dialog blocking them. MessageBoxPrompter shows QMessageBoxes.
#pragma once

#include <QString>

class QWidget;

namespace bd {

class Prompter {
 public:
  enum class SaveChoice { Save, Discard, Cancel };
  // Start after the robot was stopped part way (or finished): how to go on.
  enum class RestartChoice { Resume, Replan, Restart, Cancel };
  virtual ~Prompter() = default;
  virtual SaveChoice askSaveChanges(QWidget* parent, const QString& documentName) = 0;
  virtual bool askRestoreRecovery(QWidget* parent, const QString& when,
                                  const QString& original) = 0;
  virtual void showError(QWidget* parent, const QString& title, const QString& text) = 0;
  // A warning the user may override: true means go ahead (`proceed` names that button).
  virtual bool askProceed(QWidget* parent, const QString& title, const QString& text,
                          const QString& proceed) = 0;
  // `question` says where the robot stopped; Resume is offered only when `canResume`.
  virtual RestartChoice askRestart(QWidget* parent, const QString& question, bool canResume) = 0;
};

class MessageBoxPrompter : public Prompter {
 public:
  SaveChoice askSaveChanges(QWidget* parent, const QString& documentName) override;
  bool askRestoreRecovery(QWidget* parent, const QString& when, const QString& original) override;
  void showError(QWidget* parent, const QString& title, const QString& text) override;
  bool askProceed(QWidget* parent, const QString& title, const QString& text,
                  const QString& proceed) override;
  RestartChoice askRestart(QWidget* parent, const QString& question, bool canResume) override;
};

}  // namespace bd
