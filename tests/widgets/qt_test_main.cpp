// SPDX-License-Identifier: MIT
// The widget tests' main: a QApplication on the offscreen platform (gtest_discover_tests runs the
// binary at build time without ctest's environment, so the platform is set here, before the
// QApplication exists).
#include <gtest/gtest.h>

#include <QApplication>
#include <QTemporaryDir>

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
    qputenv("QT_QPA_PLATFORM", "offscreen");
  // Settings, recovery files and caches in a folder of this process's own: ctest runs the tests in
  // parallel processes, which would otherwise overwrite each other's settings (the language test
  // stores "ar" and reads it back).
  QTemporaryDir home;
  for (const char* name : {"XDG_CONFIG_HOME", "XDG_DATA_HOME", "XDG_CACHE_HOME"})
    qputenv(name, (home.path() + QLatin1Char('/') + QLatin1String(name)).toLocal8Bit());
  QApplication app(argc, argv);
  // The tests never touch the user's settings or recovery files.
  QApplication::setOrganizationName(QStringLiteral("BulldozerStudioTests"));
  QApplication::setApplicationName(QStringLiteral("widgets_tests"));
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
