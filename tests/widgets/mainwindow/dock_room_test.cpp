// SPDX-License-Identifier: MIT
// Issue #26, seen in the screenshots: each dock at the window sizes a class uses (1600 x 1000 and
// 1024 x 768), in English, German and Arabic, on map4 planned for real, shows what it holds
// without scrolling it away: the Fill dock's whole block grid, the Tracking dock's plot rows with
// room for their labels, the Parameters panel without a horizontal scroll bar, every Compare
// column.
#include <gtest/gtest.h>
#include <qcustomplot.h>

#include <QApplication>
#include <QDockWidget>
#include <QHeaderView>
#include <QSignalSpy>
#include <QTableView>
#include <QScrollArea>
#include <QScrollBar>
#include <QTest>
#include <memory>
#include <string>

#include "planner/registry/planner_registry.h"
#include "tests/support/build_tree_qt.h"
#include "tests/widgets/test_window.h"
#include "widgets/compare/compare_panel.h"
#include "widgets/compare/compare_views.h"
#include "widgets/fieldview/block_view.h"
#include "widgets/fieldview/fill_explorer.h"
#include "widgets/fieldview/fill_explorer_dock.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/mainwindow/translation.h"
#include "widgets/planning/plan_controller.h"
#include "widgets/tracking/tracking_panel.h"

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

// Every block inside the Blocks view, and the panel laid out no smaller than its minimum (what
// does not fit the dock scrolls; nothing is squeezed below what it needs).
void expectNothingCut(MainWindow& window, QScrollArea& scroll) {
  QWidget* panel = scroll.widget();
  EXPECT_GE(panel->height(), panel->minimumSizeHint().height());
  EXPECT_GE(panel->width(), panel->minimumSizeHint().width());
  EXPECT_FALSE(scroll.horizontalScrollBar()->isVisible());
  if (panel->height() > scroll.viewport()->height()) {
    EXPECT_TRUE(scroll.verticalScrollBar()->isVisible());
  }
  BlockView* blocks = window.findChild<FillExplorerDock*>()->explorer()->blockView();
  for (const int id : {1, blocks->blockLayout().count()})
    EXPECT_TRUE(blocks->rect().contains(blocks->blockRect(id).toAlignedRect())) << "block " << id;
}

// Drags the separator between the canvas and the Fill dock by `dy`, as a mouse does.
void dragSeparator(MainWindow& window, int dy) {
  const QRect canvas = window.centralWidget()->geometry();
  const QRect dock = window.findChild<QDockWidget*>(QStringLiteral("fillDock"))->geometry();
  const QPoint from(canvas.center().x(), (canvas.bottom() + dock.top()) / 2);
  QTest::mousePress(&window, Qt::LeftButton, {}, from);
  for (int step = 1; step <= 4; ++step) {
    QTest::mouseMove(&window, from + QPoint(0, dy * step / 4));
    QTest::qWait(10);  // the window moves its separator on a timer after each move
  }
  QTest::mouseRelease(&window, Qt::LeftButton, {}, from + QPoint(0, dy));
  QApplication::processEvents();
}

// #26: the splitter barely moved. Dragged down and up with the mouse, both sides follow it, and
// the panel stays whole (at its minimum it scrolls; nothing is cut).
TEST_F(DockRoom, TheFillDocksSplitterDragsBothWaysAndNothingIsCut) {
  auto window = windowWith("fillDock", QSize(1600, 1000), "en");
  QWidget* canvas = window->centralWidget();
  auto* dock = window->findChild<QDockWidget*>(QStringLiteral("fillDock"));
  QScrollArea* scroll = scrollOf(*window, "fillDock");
  ASSERT_NE(scroll, nullptr);
  expectNothingCut(*window, *scroll);
  for (const int dy : {120, -300, 200}) {
    SCOPED_TRACE("dragged by " + std::to_string(dy));
    const int canvasBefore = canvas->height(), dockBefore = dock->height();
    dragSeparator(*window, dy);
    EXPECT_NEAR(canvas->height() - canvasBefore, dy, 8);
    EXPECT_NEAR(dockBefore - dock->height(), dy, 8);
    EXPECT_EQ(window->height(), 1000);
    expectNothingCut(*window, *scroll);
  }
}

// The paper's figure: six plots in three rows (X, Y, theta and their errors).
QCustomPlot* trackingFigure(TrackingPanel& panel) {
  for (QCustomPlot* plot : panel.findChildren<QCustomPlot*>())
    if (plot->axisRects().size() == 6)
      return plot;
  return nullptr;
}

// How far a row's name runs along the row's height: a rotated axis title its text's length, a
// caption inside the plot its height.
int nameExtent(QCustomPlot& plot, QCPAxisRect* rect) {
  const QCPAxis* left = rect->axis(QCPAxis::atLeft);
  int extent = left->label().isEmpty()
                   ? 0
                   : QFontMetrics(left->labelFont()).horizontalAdvance(left->label());
  for (int i = 0; i < plot.itemCount(); ++i)
    if (auto* caption = qobject_cast<QCPItemText*>(plot.item(i));
        caption && caption->clipAxisRect() == rect && !caption->text().isEmpty()) {
      const int h = QFontMetrics(caption->font()).height() + caption->padding().top() +
                    caption->padding().bottom();
      extent = std::max(extent, h);
    }
  return extent;
}

// At 1600 x 1000 the three rows shared about 270 px with the error table and their rotated y
// titles ("(b) error X (m)") were longer than a row was high: they ran into each other.
TEST_F(DockRoom, TheTrackingRowsHaveRoomForTheirNamesAndTicks) {
  for (const QSize size : {QSize(1600, 1000), QSize(1024, 768)}) {
    for (const char* language : {"en", "de", "ar"}) {
      SCOPED_TRACE(where(language, size));
      auto window = windowWith("trackingDock", size, language);
      QCustomPlot* plot = trackingFigure(*window->trackingPanel());
      ASSERT_NE(plot, nullptr);
      ASSERT_TRUE(plot->isVisible());
      plot->replot(QCustomPlot::rpImmediateRefresh);
      if (size.height() >= 1000) {  // the whole dock's height, the form's and the tab bar's aside
        EXPECT_FALSE(scrollOf(*window, "trackingDock")->verticalScrollBar()->isVisible());
        EXPECT_GE(plot->height(), 300);
      }
      const int line = QFontMetrics(plot->xAxis ? plot->xAxis->tickLabelFont() : plot->font()).height();
      for (QCPAxisRect* rect : plot->axisRects()) {
        EXPECT_LE(nameExtent(*plot, rect), rect->height());
        // The value ticks a line's height apart at least: their labels never touch.
        const QCPAxis* left = rect->axis(QCPAxis::atLeft);
        const QVector<double> ticks = left->tickVector();
        ASSERT_GE(ticks.size(), 2);
        for (int i = 1; i < ticks.size(); ++i)
          EXPECT_GE(std::abs(left->coordToPixel(ticks[i]) - left->coordToPixel(ticks[i - 1])),
                    1.3 * line);
      }
    }
  }
}

// In German at 1024 x 768 the Parameters panel's form showed a horizontal scroll bar of its own.
TEST_F(DockRoom, TheParametersFormNeverScrollsSideways) {
  for (const QSize size : {QSize(1024, 768), QSize(1600, 1000)}) {
    for (const char* language : {"en", "de", "ar"}) {
      SCOPED_TRACE(where(language, size));
      auto window = windowWith("parametersDock", size, language);
      auto* form = window->findChild<QScrollArea*>(QStringLiteral("parameterScroll"));
      ASSERT_NE(form, nullptr);
      ASSERT_TRUE(form->isVisible());
      EXPECT_FALSE(form->horizontalScrollBar()->isVisible());
      EXPECT_GE(form->viewport()->width(), form->widget()->minimumSizeHint().width());
      EXPECT_FALSE(scrollOf(*window, "parametersDock")->horizontalScrollBar()->isVisible());
    }
  }
}

// At 1400 x 900 the Smoothness column was behind the table's horizontal scroll bar (whole at
// 1600): after a run every column is whole inside the table, in every language, down to 1024.
TEST_F(DockRoom, EveryCompareColumnIsWholeInTheTable) {
  for (const QSize size : {QSize(1400, 900), QSize(1024, 768), QSize(1600, 1000)}) {
    for (const char* language : {"en", "de", "ar"}) {
      SCOPED_TRACE(where(language, size));
      auto window = windowWith("compareDock", size, language);
      auto* panel = window->findChild<ComparePanel*>();
      ASSERT_NE(panel, nullptr);
      panel->setRepeats(1);
      QSignalSpy finished(panel, &ComparePanel::runFinished);
      ASSERT_TRUE(panel->run());
      ASSERT_TRUE(finished.wait(30000));
      QTest::qWait(50);  // the columns sized to the rows, the views arranged
      auto* table = window->findChild<QTableView*>(QStringLiteral("compareTable"));
      ASSERT_NE(table, nullptr);
      ASSERT_TRUE(table->isVisible());
      ASSERT_GE(table->model()->rowCount(), 5);
      EXPECT_FALSE(table->horizontalScrollBar()->isVisible());
      const QHeaderView* header = table->horizontalHeader();
      for (int c = 0; c < header->count(); ++c) {
        EXPECT_GE(header->sectionViewportPosition(c), 0) << "column " << c;
        EXPECT_LE(header->sectionViewportPosition(c) + header->sectionSize(c),
                  table->viewport()->width())
            << "column " << c;
      }
      // Where both fit (1600 x 1000), the chart stays beside the table.
      if (size.width() >= 1600) {
        EXPECT_TRUE(window->findChild<CompareViews*>()->sideBySide());
      }
    }
  }
}

}  // namespace
}  // namespace bd
