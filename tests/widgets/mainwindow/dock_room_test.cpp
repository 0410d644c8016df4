// SPDX-License-Identifier: MIT
// Issue #26, seen in the screenshots: each dock at the window sizes a class uses (1600 x 1000 and
// 1024 x 768), in English, German and Arabic, on map4 planned for real, shows what it holds
// without scrolling it away: the Fill dock's whole block grid, the Tracking dock's plot rows with
// room for their labels, the Parameters panel without a horizontal scroll bar, every Compare
// column.
#include <gtest/gtest.h>

#include <QApplication>
#include <QDockWidget>
#include <QScrollArea>
#include <QScrollBar>
#include <QTest>
#include <memory>
#include <string>

#include "planner/registry/planner_registry.h"
#include "tests/support/build_tree_qt.h"
#include "tests/widgets/test_window.h"
#include "widgets/fieldview/block_view.h"
#include "widgets/fieldview/fill_explorer.h"
#include "widgets/fieldview/fill_explorer_dock.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/mainwindow/translation.h"
#include "widgets/planning/plan_controller.h"

namespace bd {
namespace {

class DockRoom : public test::WindowTest {
 protected:
  ~DockRoom() override { setLanguage(QStringLiteral("en")); }

  // A window of `size` in `language` with map4 planned by the real planners and dock `name` open.
  std::unique_ptr<MainWindow> windowWith(const char* name, QSize size, const char* language) {
    setLanguage(QString::fromLatin1(language));
    MainWindow::Options options =
        test::windowOptions(m_prompter, m_dir.filePath(QStringLiteral("recovery")));
    options.plannerFactory = [](const std::string& planner) { return makePlanner(planner); };
    auto window = std::make_unique<MainWindow>(options);
    window->resize(size);
    window->show();
    auto* dock = window->findChild<QDockWidget*>(QString::fromLatin1(name));
    EXPECT_NE(dock, nullptr);
    if (!dock)
      return window;
    dock->show();
    dock->raise();
    EXPECT_TRUE(window->openFile(test::qSourcePath("maps/map4.yaml")));
    for (int i = 0; i < 200 && window->planController()->isBusy(); ++i)
      QTest::qWait(25);
    QTest::qWait(400);  // the Fill dock's debounce, the views updated
    QApplication::processEvents();
    return window;
  }

  static QScrollArea* scrollOf(MainWindow& window, const char* name) {
    auto* dock = window.findChild<QDockWidget*>(QString::fromLatin1(name));
    return dock ? qobject_cast<QScrollArea*>(dock->widget()) : nullptr;
  }
};

std::string where(const char* language, QSize size) {
  return std::string(language) + " at " + std::to_string(size.width()) + "x" +
         std::to_string(size.height());
}

// Docked at 1600 x 1000 the Fill panel (the real scene's minimum, not a test scene's) was laid
// out taller than the dock: it scrolled, and the Blocks view showed 6 of map4's 10 block rows.
TEST_F(DockRoom, TheFillDockShowsTheWholeBlockGridWithoutScrolling) {
  const QSize size(1600, 1000);
  for (const char* language : {"en", "de", "ar"}) {
    SCOPED_TRACE(where(language, size));
    auto window = windowWith("fillDock", size, language);
    QScrollArea* scroll = scrollOf(*window, "fillDock");
    ASSERT_NE(scroll, nullptr);
    EXPECT_FALSE(scroll->verticalScrollBar()->isVisible());
    EXPECT_LE(scroll->widget()->height(), scroll->viewport()->height());
    BlockView* blocks = window->findChild<FillExplorerDock*>()->explorer()->blockView();
    const BlockLayout& layout = blocks->blockLayout();
    ASSERT_EQ(layout.rows, 10);
    ASSERT_TRUE(blocks->isVisible());
    // The first and the last block (every row between), where the dock's viewport shows them.
    const QRect shown = scroll->viewport()->rect();
    for (const int id : {1, layout.count()}) {
      const QRectF r = blocks->blockRect(id);
      const QRect inViewport(blocks->mapTo(scroll->viewport(), r.topLeft().toPoint()),
                             blocks->mapTo(scroll->viewport(), r.bottomRight().toPoint()));
      EXPECT_TRUE(shown.contains(inViewport)) << "block " << id;
      EXPECT_TRUE(blocks->rect().contains(r.toAlignedRect())) << "block " << id;
    }
  }
}

}  // namespace
}  // namespace bd
