// SPDX-License-Identifier: MIT
#pragma once

#include <QScrollArea>

namespace bd {

// A dock's contents in a scroll area (issue #26: the Tracking dock grew a 1600 x 1000 window to
// 1066 px, past a 1000 px screen). It asks for the contents' own size, up to half the window (the
// canvas keeps the other half), and for as little height as a few rows, so a short dock scrolls
// its contents instead of growing the window; but it is never narrower than the contents' minimum
// width, and the contents are laid out at the area's size, never below their minimum: not at
// their preferred height (QScrollArea lays out a word-wrapping panel at its preferred height for
// the width, so the Fill panel scrolled in a dock it fitted) nor narrower than their minimum width
// (QScrollArea narrows such a panel until its preferred height fits: the Tools dock's buttons
// were cut, under a horizontal scroll bar).
class DockScrollArea : public QScrollArea {
 public:
  DockScrollArea(QWidget* window, QWidget* parent);

  // Scrolls `contents` (QScrollArea::setWidget), following their layout's changes.
  void setContents(QWidget* contents);

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  void fitContents();
  QSize leastContentsSize() const;
  // The contents' size for a viewport of `area`: the area, or the contents' minimum where that is
  // larger (the minimum height at that width for a word-wrapping panel), within their maximum.
  QSize contentsSizeFor(QSize area) const;

  QWidget* m_window;
};

}  // namespace bd
