// SPDX-License-Identifier: MIT
// Issue #26: no dock grows the window past the size it was given (opening the Tracking dock grew
// a 1600 x 1000 window to 1066 px and a 1024 x 768 one to 1360-1540 x 1066; the Fill dock a
// 1024 x 768 one to 1024 x 793): every dock, in English, German and Arabic, at both sizes; and
// none is laid out narrower than its contents' minimum.
#include <gtest/gtest.h>

#include <QApplication>
#include <QDockWidget>
#include <QScrollArea>
#include <QScrollBar>
#include <QTemporaryDir>
#include <QTest>

#include "tests/widgets/scripted_prompter.h"
#include "tests/widgets/test_window.h"
#include "widgets/document/map_document.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/mainwindow/translation.h"

namespace bd {
namespace {

class DockSizeTest : public ::testing::Test {
 protected:
  ~DockSizeTest() override { setLanguage(QStringLiteral("en")); }
  QTemporaryDir m_dir;
  test::ScriptedPrompter m_prompter;
};

TEST_F(DockSizeTest, NoDockGrowsTheWindowPastTheSizeItWasGiven) {  // #26
  const char* docks[] = {"toolsDock", "parametersDock", "historyDock", "trackingDock",
                         "fillDock",  "compareDock",    "robotDock"};
  const QSize sizes[] = {{1024, 768}, {1600, 1000}};
  for (const char* language : {"en", "de", "ar"}) {
    setLanguage(QString::fromLatin1(language));
    for (const QSize& size : sizes) {
      for (const char* name : docks) {
        SCOPED_TRACE(std::string(language) + " " + name + " at " + std::to_string(size.width()) +
                     "x" + std::to_string(size.height()));
        MainWindow window(test::windowOptions(m_prompter, m_dir.path()));
        window.document()->load(OccupancyGrid(100, 100), {5.5, 5.5}, {90.5, 90.5}, "fake", {}, {});
        window.resize(size);
        window.show();
        auto* dock = window.findChild<QDockWidget*>(QString::fromLatin1(name));
        ASSERT_NE(dock, nullptr);
        dock->show();
        dock->raise();
        QApplication::processEvents();
        QTest::qWait(20);
        EXPECT_EQ(window.width(), size.width());
        EXPECT_EQ(window.height(), size.height());
        EXPECT_LE(window.minimumSizeHint().width(), size.width());
        EXPECT_LE(window.minimumSizeHint().height(), size.height());
        // Its contents are never laid out narrower than their minimum, so no dock scrolls
        // sideways (the Tools dock's buttons were cut, under a horizontal scroll bar).
        auto* scroll = qobject_cast<QScrollArea*>(dock->widget());
        if (name != std::string("historyDock")) {  // History is a list view: it scrolls itself
          ASSERT_NE(scroll, nullptr);
          ASSERT_NE(scroll->widget(), nullptr);
          EXPECT_GE(scroll->widget()->width(), scroll->widget()->minimumSizeHint().width());
          EXPECT_FALSE(scroll->horizontalScrollBar()->isVisible());
        }
      }
    }
  }
}

}  // namespace
}  // namespace bd
