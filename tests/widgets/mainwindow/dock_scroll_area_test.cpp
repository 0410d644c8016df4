// SPDX-License-Identifier: MIT
// Issue #26: the scroll area every dock sits in lays its contents out at the area's size, never
// below their minimum: QScrollArea laid a word-wrapping panel out at its preferred height (the
// Fill panel scrolled in a dock it fitted) and narrowed one below its minimum width until its
// preferred height fitted (the Tools dock's buttons were cut, under a horizontal scroll bar).
#include "widgets/mainwindow/dock_scroll_area.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QLabel>
#include <QPushButton>
#include <QScrollBar>
#include <QTest>
#include <QVBoxLayout>

namespace bd {
namespace {

// A view that would like 700 px of height and needs 150, as the Fill dock's Blocks view.
class TallView : public QPushButton {
 public:
  TallView() : QPushButton(QStringLiteral("A button wider than the narrowest area")) {
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  }
  QSize sizeHint() const override { return {600, 700}; }
  QSize minimumSizeHint() const override { return {250, 150}; }
};

// A panel like the Fill dock's: a wrapped sentence over the view.
struct Panel {
  Panel() : widget(new QWidget) {
    auto* layout = new QVBoxLayout(widget);
    auto* sentence =
        new QLabel(QStringLiteral("A sentence long enough to wrap over two lines or "
                                  "more when the panel is narrow enough for that"));
    sentence->setWordWrap(true);
    layout->addWidget(sentence);
    view = new TallView;
    layout->addWidget(view, 1);
  }
  QWidget* widget;
  TallView* view;
};

class Window : public QWidget {
 public:
  QSize sizeHint() const override { return {1600, 1000}; }
};

// A window of `size` with the panel in a DockScrollArea (owned by the window).
struct Docked {
  explicit Docked(QSize size) : area(new DockScrollArea(&window, &window)) {
    window.resize(size);
    area->setContents(panel.widget);
  }
  Window window;
  Panel panel;
  DockScrollArea* area;
};

TEST(DockScrollArea, LaysAWrappingPanelOutAtTheAreasHeightNotItsPreferredOne) {
  Docked d({1600, 1000});
  Window& window = d.window;
  Panel& panel = d.panel;
  DockScrollArea* area = d.area;
  area->setGeometry(0, 0, 900, 300);
  window.show();
  QApplication::processEvents();
  ASSERT_GT(panel.widget->layout()->heightForWidth(900), 0);
  EXPECT_EQ(panel.widget->height(), area->viewport()->height());
  EXPECT_EQ(panel.widget->width(), area->viewport()->width());
  EXPECT_FALSE(area->verticalScrollBar()->isVisible());
  EXPECT_FALSE(area->horizontalScrollBar()->isVisible());
}

TEST(DockScrollArea, NeverLaysThePanelOutNarrowerThanItsMinimum) {
  Docked d({1600, 1000});
  Window& window = d.window;
  Panel& panel = d.panel;
  DockScrollArea* area = d.area;
  window.show();
  // The area asks for the panel's minimum width and a vertical bar beside it...
  const int least = panel.widget->minimumSizeHint().width();
  EXPECT_GE(area->minimumSizeHint().width(), least + area->verticalScrollBar()->sizeHint().width());
  // ...and, made lower than the panel can be, scrolls it up and down at that width or wider.
  area->setGeometry(0, 0, area->minimumSizeHint().width(), 120);
  QApplication::processEvents();
  EXPECT_GE(panel.widget->width(), least);
  EXPECT_GE(panel.widget->height(), panel.widget->minimumSizeHint().height());
  EXPECT_TRUE(area->verticalScrollBar()->isVisible());
  EXPECT_FALSE(area->horizontalScrollBar()->isVisible());
  EXPECT_GE(panel.view->width(), panel.view->minimumSizeHint().width());
}

TEST(DockScrollArea, AsksForAtMostHalfTheWindow) {
  Docked d({1200, 800});
  DockScrollArea* area = d.area;
  EXPECT_LE(area->sizeHint().height(), 400);
  EXPECT_LE(area->sizeHint().width(), 600);
  EXPECT_LE(area->minimumSizeHint().height(), 100);
}

}  // namespace
}  // namespace bd
