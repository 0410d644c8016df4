// SPDX-License-Identifier: MIT
// The main window as the widget tests make it: scripted answers instead of dialogs, the fake
// planner, recovery files in the test's own directory, no persisted settings.
#pragma once

#include <QString>
#include <memory>

#include "tests/widgets/fake_planner.h"
#include "tests/widgets/scripted_prompter.h"
#include "widgets/mainwindow/main_window.h"

namespace bd::test {

inline MainWindow::Options windowOptions(ScriptedPrompter& prompter, const QString& recoveryDir) {
  MainWindow::Options options;
  options.prompter = &prompter;
  options.plannerFactory = [](const std::string&) { return std::make_unique<FakePlanner>(); };
  options.recoveryDir = recoveryDir;
  options.restoreSettings = false;
  return options;
}

}  // namespace bd::test
