// SPDX-License-Identifier: MIT
#include "widgets/mainwindow/translation.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QMenu>
#include <QMenuBar>
#include <QTemporaryDir>
#include <memory>

#include "tests/widgets/test_window.h"
#include "widgets/mainwindow/main_window.h"

namespace bd {
namespace {

QStringList menuTitles(const MainWindow& window) {
  QStringList titles;
  for (QAction* a : window.menuBar()->actions())
    titles << a->text();
  return titles;
}

std::unique_ptr<MainWindow> window(test::ScriptedPrompter& prompter, const QTemporaryDir& dir) {
  return std::make_unique<MainWindow>(test::windowOptions(prompter, dir.path()));
}

// The German translation is compiled into the resources and changes what the window says;
// English (the source language) has none, and installing it removes the German one again.
TEST(Translation, GermanMenusAndBackToEnglish) {
  test::ScriptedPrompter prompter;
  QTemporaryDir dir;
  const QStringList english = menuTitles(*window(prompter, dir));
  ASSERT_TRUE(english.contains(QStringLiteral("&File"))) << english.join(' ').toStdString();

  ASSERT_TRUE(installTranslation(*qApp, QLocale(QLocale::German, QLocale::Germany)));
  const QStringList german = menuTitles(*window(prompter, dir));
  EXPECT_TRUE(german.contains(QStringLiteral("&Datei"))) << german.join(' ').toStdString();
  EXPECT_EQ(german.size(), english.size());
  EXPECT_NE(german, english);

  EXPECT_FALSE(installTranslation(*qApp, QLocale(QLocale::English)));
  EXPECT_EQ(menuTitles(*window(prompter, dir)), english);
}

}  // namespace
}  // namespace bd
