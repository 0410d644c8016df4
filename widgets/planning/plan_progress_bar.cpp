// SPDX-License-Identifier: MIT
#include "widgets/planning/plan_progress_bar.h"

#include <QHBoxLayout>
#include <QProgressBar>
#include <QToolButton>

namespace bd {

PlanProgressBar::PlanProgressBar(QAction* cancel, QWidget* parent)
    : QWidget(parent), m_bar(new QProgressBar(this)), m_cancel(new QToolButton(this)) {
  setObjectName(QStringLiteral("planProgress"));
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(4);
  m_bar->setMinimumWidth(160);
  m_bar->setMaximumWidth(220);
  m_bar->setTextVisible(true);
  m_cancel->setDefaultAction(cancel);
  m_cancel->setToolButtonStyle(Qt::ToolButtonTextOnly);
  layout->addWidget(m_bar);
  layout->addWidget(m_cancel);
  restart();
}

void PlanProgressBar::restart() {
  m_bar->setRange(0, 0);
  m_bar->setValue(0);
  m_bar->setFormat(tr("Planning..."));
}

void PlanProgressBar::setProgress(int done, int total, const QString& phase) {
  if (total <= 0)
    return;
  m_bar->setFormat(tr("%1/%2 %3").arg(done).arg(total).arg(phase));
  m_bar->setRange(0, total);
  m_bar->setValue(done);
}

int PlanProgressBar::done() const {
  return m_bar->value();
}

int PlanProgressBar::total() const {
  return m_bar->maximum();
}

QString PlanProgressBar::text() const {
  return m_bar->format();
}

}  // namespace bd
