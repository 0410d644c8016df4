// SPDX-License-Identifier: MIT
#include "widgets/mainwindow/dock_scroll_area.h"

#include <QEvent>
#include <QLayout>
#include <QScrollBar>
#include <algorithm>

namespace bd {

namespace {

constexpr int kLeastHeight = 80;  // a dock squeezed to a few rows still shows some of itself

}  // namespace

DockScrollArea::DockScrollArea(QWidget* window, QWidget* parent)
    : QScrollArea(parent), m_window(window) {
  setFrameShape(QFrame::NoFrame);
  setWidgetResizable(false);  // sized by fitContents, not by QScrollArea (see the header)
}

QSize DockScrollArea::sizeHint() const {
  if (!widget())
    return QScrollArea::sizeHint();
  const QSize half = m_window->size() / 2;
  const QSize wanted = widget()->sizeHint().expandedTo(leastContentsSize());
  return wanted.boundedTo(half.isEmpty() ? QSize(640, 480) : half).expandedTo(minimumSizeHint());
}

// The contents' minimum width and a vertical scroll bar beside it: the area never makes the
// contents narrower than they can be laid out; only their height scrolls.
QSize DockScrollArea::minimumSizeHint() const {
  if (!widget())
    return QScrollArea::minimumSizeHint();
  const QSize least = leastContentsSize();
  const int frame = 2 * frameWidth();
  const int bar = verticalScrollBar()->sizeHint().width();
  return {least.width() + bar + frame, std::min(least.height(), kLeastHeight) + frame};
}

QSize DockScrollArea::leastContentsSize() const {
  const QWidget* w = widget();
  QSize least = w->minimumSizeHint().expandedTo(QSize(0, 0));
  if (w->minimumWidth() > 0)
    least.setWidth(w->minimumWidth());
  if (w->minimumHeight() > 0)
    least.setHeight(w->minimumHeight());
  return least;
}

QSize DockScrollArea::contentsSizeFor(QSize area) const {
  const QWidget* w = widget();
  if (!w)
    return area;
  const QSize least = leastContentsSize();
  const int width =
      std::clamp(area.width(), least.width(), std::max(least.width(), w->maximumWidth()));
  int lowest = least.height();
  if (const QLayout* layout = w->layout(); layout && layout->hasHeightForWidth())
    lowest = std::max(lowest, layout->minimumHeightForWidth(width));
  const int height = std::clamp(area.height(), lowest, std::max(lowest, w->maximumHeight()));
  return {width, height};
}

// The viewport without scroll bars, then with the one(s) the contents need; the bars follow the
// size given (QScrollArea sets their ranges when the contents are resized).
void DockScrollArea::fitContents() {
  QWidget* w = widget();
  if (!w)
    return;
  QSize area = maximumViewportSize();
  QSize size = contentsSizeFor(area);
  const int barWidth = verticalScrollBar()->sizeHint().width();
  const int barHeight = horizontalScrollBar()->sizeHint().height();
  bool vertical = false, horizontal = false;
  for (int pass = 0; pass < 2; ++pass) {
    if (!vertical && size.height() > area.height()) {
      vertical = true;
      area.rwidth() -= barWidth;
    }
    if (!horizontal && size.width() > area.width()) {
      horizontal = true;
      area.rheight() -= barHeight;
    }
    size = contentsSizeFor(area);
  }
  if (w->size() != size)
    w->resize(size);
}

void DockScrollArea::setContents(QWidget* contents) {
  setWidget(contents);
  contents->installEventFilter(this);
  fitContents();
}

bool DockScrollArea::eventFilter(QObject* watched, QEvent* event) {
  const bool done = QScrollArea::eventFilter(watched, event);
  if (watched == widget() && event->type() == QEvent::LayoutRequest) {
    updateGeometry();  // the contents' minimum may have changed (another tab, another language)
    fitContents();
  }
  return done;
}

void DockScrollArea::resizeEvent(QResizeEvent* event) {
  QScrollArea::resizeEvent(event);
  fitContents();
}

}  // namespace bd
