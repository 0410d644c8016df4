// SPDX-License-Identifier: MIT
// The status bar's plan progress (issue #13): phases done out of total with the phase just
// finished ("3/8 blocks"), and a Cancel button. Until the planner reports a first phase (or for
// a planner that reports none) the bar is a busy indicator.
#pragma once

#include <QWidget>

class QAction;
class QProgressBar;
class QToolButton;

namespace bd {

class PlanProgressBar : public QWidget {
  Q_OBJECT

 public:
  // `cancel` is the window's Cancel action; the button triggers it.
  explicit PlanProgressBar(QAction* cancel, QWidget* parent = nullptr);

  void restart();  // a new plan started: busy, nothing done yet
  void setProgress(int done, int total, const QString& phase);

  int done() const;
  int total() const;
  QString text() const;
  QProgressBar* bar() const { return m_bar; }
  QToolButton* cancelButton() const { return m_cancel; }

 private:
  QProgressBar* m_bar;
  QToolButton* m_cancel;
};

}  // namespace bd
