// SPDX-License-Identifier: MIT
// The main window as the widget tests make it: scripted answers instead of dialogs, the fake
// planner, recovery files in the test's own directory, no persisted settings.
#pragma once

#include <gtest/gtest.h>

#include <QString>
#include <QTemporaryDir>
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

// The fixture of the window tests: a temporary folder (recovery files under recovery/), the
// scripted prompter, and a window made with both.
class WindowTest : public ::testing::Test {
 protected:
  std::unique_ptr<MainWindow> makeWindow() {
    return std::make_unique<MainWindow>(
        windowOptions(m_prompter, m_dir.filePath(QStringLiteral("recovery"))));
  }
  QString file(const QString& name) const { return m_dir.filePath(name); }

  QTemporaryDir m_dir;
  ScriptedPrompter m_prompter;
};

}  // namespace bd::test
