// SPDX-License-Identifier: MIT
#include "widgets/fieldview/fill_explorer_dock.h"

#include <QEvent>

#include "widgets/fieldview/fill_explorer.h"

namespace bd {

FillExplorerDock::FillExplorerDock(QWidget* parent) : QDockWidget(parent) {
  m_texts.bind([this] { setWindowTitle(tr("Fill")); });
  setObjectName(QStringLiteral("fillDock"));
  m_explorer = new FillExplorer(this);
  setWidget(m_explorer);
  m_debounce.setSingleShot(true);
  m_debounce.setInterval(250);
  connect(&m_debounce, &QTimer::timeout, this, &FillExplorerDock::refresh);
  connect(this, &QDockWidget::visibilityChanged, this, [this](bool visible) {
    if (visible)
      QTimer::singleShot(0, this, &FillExplorerDock::refresh);
  });
}

void FillExplorerDock::setPlan(const std::optional<PlanResponse>& plan) {
  if (!plan || !plan->result.artifacts)
    return;  // another planner's result: keep showing the last fill
  m_pending = plan;
  m_debounce.start();
}

void FillExplorerDock::refresh() {
  if (!isVisible() || !m_pending || m_pending->result.artifacts == m_shown)
    return;
  m_shown = m_pending->result.artifacts;
  m_explorer->setScene(fillSceneOf(*m_pending));
}

FillScene fillSceneOf(const PlanResponse& plan) {
  FillScene scene;
  if (!plan.result.artifacts)
    return scene;
  const BulldozerArtifacts& field = *plan.result.artifacts;
  const OccupancyGrid empty;
  const OccupancyGrid& map = plan.problem.map ? *plan.problem.map : empty;
  const int goalBlock = field.blocks.nodeAt(plan.problem.goal);
  scene = makeFillScene(map, field.field, field.blocks, goalBlock, field.fill,
                        plan.problem.goal, plan.problem.start);
  scene.path = plan.result.path;
  scene.construction = field.construction;
  return scene;
}

void FillExplorerDock::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) {
    m_texts.retranslate();
  }
  QDockWidget::changeEvent(event);
}

}  // namespace bd
