// SPDX-License-Identifier: MIT
// A Prompter for the widget tests: answers every question as told and records the errors,
// without a dialog.
#pragma once

#include <QString>
#include <QStringList>

#include "widgets/common/prompter.h"

namespace bd::test {

class ScriptedPrompter : public Prompter {
 public:
  SaveChoice askSaveChanges(QWidget*, const QString&) override {
    ++saveQuestions;
    return saveAnswer;
  }
  bool askRestoreRecovery(QWidget*, const QString&, const QString& original) override {
    ++restoreQuestions;
    restoreOriginal = original;
    return restoreAnswer;
  }
  void showError(QWidget*, const QString&, const QString& text) override { errors << text; }
  bool askProceed(QWidget*, const QString&, const QString& text, const QString&) override {
    warnings << text;
    return proceedAnswer;
  }

  RestartChoice askRestart(QWidget*, const QString& question, bool canResume) override {
    restartQuestions << question;
    lastCanResume = canResume;
    return restartAnswer;
  }

  SaveChoice saveAnswer = SaveChoice::Discard;
  RestartChoice restartAnswer = RestartChoice::Cancel;
  QStringList restartQuestions;
  bool lastCanResume = false;
  bool restoreAnswer = true;
  int saveQuestions = 0, restoreQuestions = 0;
  QString restoreOriginal;
  QStringList errors;
  bool proceedAnswer = true;
  QStringList warnings;  // the texts askProceed was asked
};

}  // namespace bd::test
