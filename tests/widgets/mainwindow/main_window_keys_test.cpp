// SPDX-License-Identifier: MIT
// Issue #26, the small things: the platform's standard keys (Ctrl+Y redoes), the toolbar's
// tooltips, an Undo button that keeps its width whatever the edit is called, and Save As that
// starts in the user's folder rather than among the shipped examples.
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QTest>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>

#include "tests/support/build_tree_qt.h"
#include "tests/widgets/test_window.h"
#include "widgets/canvas/map_canvas.h"
#include "widgets/document/map_document.h"
#include "widgets/mainwindow/action_keys.h"
#include "widgets/mainwindow/main_window.h"

namespace bd {
namespace {

using MainWindowKeysTest = test::WindowTest;

TEST_F(MainWindowKeysTest, CtrlYRedoesAsDoTheRedoKeysOfThePlatform) {
  auto window = makeWindow();
  window->show();
  window->activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(window.get()));
  auto* redo = window->findChild<QAction*>(QStringLiteral("redo"));
  ASSERT_NE(redo, nullptr);
  for (const QKeySequence& key : QKeySequence::keyBindings(QKeySequence::Redo))
    EXPECT_TRUE(redo->shortcuts().contains(key)) << key.toString().toStdString();

  MapDocument* document = window->document();
  document->newMap(40, 30, 0.05);
  document->undoStack()->undo();
  ASSERT_NE(document->map().width(), 40);
  QTest::keyClick(window->canvas(), Qt::Key_Y, Qt::ControlModifier);
  EXPECT_EQ(document->map().width(), 40) << "Ctrl+Y did not redo";
  const QKeySequence ctrlShiftZ(Qt::CTRL | Qt::SHIFT | Qt::Key_Z);
  if (QKeySequence::keyBindings(QKeySequence::Redo).contains(ctrlShiftZ)) {
    document->undoStack()->undo();
    QTest::keyClick(window->canvas(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    EXPECT_EQ(document->map().width(), 40) << "Ctrl+Shift+Z did not redo";
  }
}

TEST_F(MainWindowKeysTest, EveryToolbarButtonHasATooltipThatSaysMoreThanItsName) {
  auto window = makeWindow();
  auto* bar = window->findChild<QToolBar*>(QStringLiteral("mainToolBar"));
  ASSERT_NE(bar, nullptr);
  int buttons = 0;
  for (QAction* action : bar->actions()) {
    if (action->isSeparator())
      continue;
    ++buttons;
    const QString name = stripMnemonic(action->text());
    EXPECT_FALSE(action->toolTip().isEmpty()) << name.toStdString();
    EXPECT_NE(action->toolTip(), name) << name.toStdString() << " has no tooltip of its own";
  }
  EXPECT_GE(buttons, 7);
}

TEST_F(MainWindowKeysTest, TheToolbarDoesNotShiftWhenTheUndoTextChanges) {
  auto window = makeWindow();
  window->resize(1400, 900);
  window->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
  auto* bar = window->findChild<QToolBar*>(QStringLiteral("mainToolBar"));
  auto* undo = window->findChild<QAction*>(QStringLiteral("undo"));
  auto* plan = window->findChild<QAction*>(QStringLiteral("plan"));
  ASSERT_TRUE(bar && undo && plan);
  const QRect planBefore = bar->widgetForAction(plan)->geometry();
  window->document()->resizeMap(123, 45);  // "Undo Resize Map to 123 x 45"
  QApplication::processEvents();
  ASSERT_TRUE(undo->text().contains(QStringLiteral("123")));
  EXPECT_EQ(bar->widgetForAction(plan)->geometry(), planBefore);
  EXPECT_TRUE(undo->toolTip().contains(QStringLiteral("Resize Map to 123 x 45")))
      << undo->toolTip().toStdString();
  auto* button = qobject_cast<QToolButton*>(bar->widgetForAction(undo));
  ASSERT_NE(button, nullptr);
  EXPECT_EQ(button->toolButtonStyle(), Qt::ToolButtonIconOnly);
}

TEST_F(MainWindowKeysTest, SaveAsStartsInTheUsersFolderNotAmongTheShippedExamples) {
  auto window = makeWindow();
  ASSERT_TRUE(window->openFile(test::qSourcePath("maps/map4.yaml")));
  const QString maps = QFileInfo(test::qSourcePath("maps")).canonicalFilePath();
  const QString first = window->saveSuggestion();
  EXPECT_FALSE(QFileInfo(first).absolutePath().startsWith(maps)) << first.toStdString();
  EXPECT_TRUE(QFileInfo(first).fileName().startsWith(QStringLiteral("map4")))
      << first.toStdString();
  // Once the user saved somewhere, an example opened again suggests that folder.
  ASSERT_TRUE(window->saveTo(file(QStringLiteral("mine.yaml"))));
  ASSERT_TRUE(window->openFile(test::qSourcePath("maps/map4.yaml")));
  EXPECT_EQ(QFileInfo(window->saveSuggestion()).absolutePath(),
            QFileInfo(m_dir.path()).absoluteFilePath());
}

}  // namespace
}  // namespace bd
