// SPDX-License-Identifier: MIT
// MainWindow: what it does with the plan session's plans: draws them on the canvas, says their
// status and progress in the status bar, hands them to the Fill dock and (re-plan from here) to
// the robot, and shows live mode as the session applies it on the Live Mode action.
#include <QAction>
#include <QLabel>
#include <QStatusBar>
#include <cmath>
#include <memory>
#include <utility>

#include "planner/registry/planner_registry.h"
#include "widgets/canvas/map_canvas.h"
#include "widgets/document/map_document.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/planning/plan_controller.h"
#include "widgets/planning/plan_progress_bar.h"
#include "widgets/planning/plan_session.h"
#include "widgets/planning/robot_fixes.h"
#include "widgets/tools/abstract_tool.h"

namespace bd {

void MainWindow::createPlanSession() {
  PlanSession* session = m_session.get();
  connect(session, &PlanSession::resultShown, this, &MainWindow::onPlanResult);
  connect(session, &PlanSession::cleared, m_canvas, &MapCanvas::clearPlan);
  // Issue #26: a plan that no longer belongs to the map is drawn as stale until the new one.
  connect(session, &PlanSession::staleChanged, m_canvas, &MapCanvas::setPlanStale);
  connect(session, &PlanSession::liveModeChanged, this, &MainWindow::showLiveMode);
  connect(session, &PlanSession::liveHeldBackBySize, this, [this](int side) {
    statusBar()->showMessage(
        tr("Maps larger than %1 x %1 re-plan when you release the mouse; press F5 to plan.")
            .arg(side),
        8000);
  });
  connect(session, &PlanSession::liveHeldBackBySpeed, this, [this](double wallMs) {
    statusBar()->showMessage(
        tr("Re-plans take %1 ms: live mode now re-plans when you release the mouse (Ctrl+L turns "
           "it back on).")
            .arg(std::lround(wallMs)),
        10000);
  });
  connect(m_canvas, &MapCanvas::editStarted, session, &PlanSession::editStarted);
  connect(m_canvas, &MapCanvas::editFinished, session, &PlanSession::editFinished);
  PlanController* planner = session->controller();
  connect(planner, &PlanController::busyChanged, this, [this](bool busy) {
    m_canvas->setBusy(busy);
    m_cancelAction->setEnabled(busy);
    if (busy) {
      m_progress->restart();
      m_progressDelay.start();
    } else {
      m_progressDelay.stop();
      m_progress->hide();
    }
  });
  connect(planner, &PlanController::progressChanged, this,
          [this](quint64, int done, int total, const QString& phase) {
            m_progress->setProgress(done, total, phase);
          });
  connect(planner, &PlanController::started, this, [this] { m_progress->restart(); });
  m_progressDelay.setSingleShot(true);
  m_progressDelay.setInterval(300);
  connect(&m_progressDelay, &QTimer::timeout, this, [this] {
    m_progress->show();
    m_planLabel->setText(tr("Planning..."));
  });
}

PlanController* MainWindow::planController() const {
  return m_session->controller();
}

bool MainWindow::liveMode() const {
  return m_session->liveMode();
}

bool MainWindow::plansOnRelease() const {
  return m_session->plansOnRelease();
}

void MainWindow::setLiveMode(bool on) {
  m_session->setLiveMode(on);
}

void MainWindow::showLiveMode(bool on) {
  if (m_liveAction && m_liveAction->isChecked() != on) {
    const QSignalBlocker block(m_liveAction);
    m_liveAction->setChecked(on);
  }
}

void MainWindow::plan() {
  m_session->plan();
}

void MainWindow::cancelPlan() {
  if (AbstractTool* tool = m_canvas->tool())
    tool->cancel();
  m_session->cancel();
}

void MainWindow::onPlanResult(const PlanResponse& response) {
  m_canvas->setPlan(response);
  m_canvas->setPlanStale(m_session->isStale());
  showRobotFixes(response);
  showPlanStatus(response);
  sendReplannedPath(response);
  emit planShown(response.result.ok());
}

void MainWindow::showRobotFixes(const PlanResponse& response) {
  for (QAction* action : std::as_const(m_robotFixes))
    action->deleteLater();  // one of them may be the one being triggered
  m_robotFixes.clear();
  const std::unique_ptr<Planner> planner = m_options.plannerFactory
                                               ? m_options.plannerFactory(response.plannerName)
                                               : makePlanner(response.plannerName);
  const ParameterSpecs specs = planner ? planner->parameters() : ParameterSpecs{};
  int k = 0;
  for (const RobotFix& fix : tooNarrowFixes(response, specs, m_document->parameters())) {
    auto* action = new QAction(fix.label, this);
    action->setObjectName(QStringLiteral("robotFix%1").arg(k++));
    connect(action, &QAction::triggered, this,
            [this, parameters = fix.parameters] { m_document->changeRobot(parameters); });
    m_robotFixes.push_back(action);
  }
  m_canvas->setBannerActions(m_robotFixes);
}

}  // namespace bd
