// SPDX-License-Identifier: MIT
// The window's icons and the shipped examples: every tool and toolbar action has an icon that
// draws something, with its text beside it; the window icon comes in every size the desktop
// uses; File > Open Example lists the maps/ folder and opens what is picked.
#include "widgets/mainwindow/app_icons.h"

#include <gtest/gtest.h>

#include <QAction>
#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QMenu>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QToolBar>
#include <QToolButton>

#include "tests/support/build_tree_qt.h"
#include "tests/widgets/scripted_prompter.h"
#include "tests/widgets/test_window.h"
#include "widgets/document/map_document.h"
#include "widgets/mainwindow/main_window.h"

namespace bd {
namespace {

// Pixels of `icon` at 24 x 24 that are not transparent.
int paintedPixels(const QIcon& icon) {
  const QImage image = icon.pixmap(QSize(24, 24)).toImage();
  int painted = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      painted += qAlpha(image.pixel(x, y)) > 0;
  return painted;
}

class AppIconsTest : public test::WindowTest {};

TEST_F(AppIconsTest, EveryToolAndToolbarActionHasAnIconWithItsTextBesideIt) {
  auto window = makeWindow();
  QStringList named;
  for (QAction* action : window->findChildren<QAction*>()) {
    const QString name = action->objectName();
    if (!name.startsWith(QLatin1String("tool_")) &&
        !QStringList{"undo", "redo", "plan", "cancel", "live", "pixelGrid", "blockGrid"}.contains(
            name))
      continue;
    named << name;
    ASSERT_FALSE(action->icon().isNull()) << name.toStdString();
    EXPECT_GT(paintedPixels(action->icon()), 20) << name.toStdString() << " draws nothing";
    EXPECT_FALSE(action->text().isEmpty()) << name.toStdString();
  }
  EXPECT_EQ(named.size(), 9 + 7) << named.join(' ').toStdString();

  auto* bar = window->findChild<QToolBar*>(QStringLiteral("mainToolBar"));
  ASSERT_NE(bar, nullptr);
  EXPECT_EQ(bar->toolButtonStyle(), Qt::ToolButtonTextBesideIcon);
  int toolButtons = 0;
  for (QToolButton* button : window->findChildren<QToolButton*>()) {
    QAction* action = button->defaultAction();
    if (!action || !action->objectName().startsWith(QLatin1String("tool_")))
      continue;
    ++toolButtons;
    EXPECT_EQ(button->toolButtonStyle(), Qt::ToolButtonTextBesideIcon);
  }
  EXPECT_EQ(toolButtons, 9);
}

TEST_F(AppIconsTest, TheWindowIconComesInEverySizeTheDesktopUses) {
  auto window = makeWindow();
  const QList<QSize> sizes = window->windowIcon().availableSizes();
  for (int size : {16, 24, 32, 48, 64, 128, 256})
    EXPECT_TRUE(sizes.contains(QSize(size, size))) << size;
  EXPECT_GT(paintedPixels(window->windowIcon()), 200);
}

TEST_F(AppIconsTest, OpenExampleListsTheShippedMapsAndOpensThePickedOne) {
  auto window = makeWindow();
  auto* menu = window->findChild<QMenu*>(QStringLiteral("exampleMenu"));
  ASSERT_NE(menu, nullptr);
  QStringList listed;
  for (QAction* action : menu->actions())
    listed << action->text();
  // The test runs inside the build tree: the examples are the source tree's maps/*.yaml.
  QStringList expected;
  for (const QFileInfo& info :
       QDir(test::qSourcePath("maps")).entryInfoList({"*.yaml"}, QDir::Files))
    expected << info.completeBaseName();
  expected.sort();
  ASSERT_GE(expected.size(), 4);
  EXPECT_EQ(listed, expected);
  EXPECT_TRUE(menu->isEnabled());

  QSignalSpy opened(window.get(), &MainWindow::fileOpened);
  for (QAction* action : menu->actions())
    if (action->text() == QLatin1String("map1"))
      action->trigger();
  ASSERT_TRUE(opened.wait(20000));  // read in the background
  EXPECT_EQ(QFileInfo(window->document()->filePath()).canonicalFilePath(),
            QFileInfo(test::qSourcePath("maps/map1.yaml")).canonicalFilePath());
}

}  // namespace
}  // namespace bd
