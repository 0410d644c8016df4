// SPDX-License-Identifier: MIT
// MainWindow: the Robot dock and what it shows elsewhere (the robot's pose, trail and current
// waypoint on the canvas, the trail on the tracking plot, problems in the status bar), and Send
// path with its footprint warning.
#include <QDockWidget>
#include <QStatusBar>

#include "planner/core/input_error.h"
#include "planner/link/mission_items.h"
#include "planner/planning/planner_registry.h"
#include "widgets/canvas/map_canvas.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/mainwindow/prompter.h"
#include "widgets/robot/robot_panel.h"
#include "widgets/tracking/tracking_panel.h"

namespace bd {

namespace {

constexpr std::uint8_t kVehicleSystem = 1, kVehicleComponent = 1;  // PROTOCOL.md's vehicle ids

// The robot radius (metres) the plan's obstacles were inflated by; 0 for a planner without one.
double plannedRobotRadius(const PlanResponse& plan) {
  const auto planner = makePlanner(plan.plannerName);
  if (!planner)
    return 0.0;
  const ParameterSpecs specs = planner->parameters();
  const bool has = std::any_of(specs.begin(), specs.end(),
                               [](const ParameterSpec& s) { return s.name == "robot-radius"; });
  try {
    return has ? getDouble(specs, plan.problem.parameters, "robot-radius") : 0.0;
  } catch (const InputError&) {
    return 0.0;
  }
}

}  // namespace

void MainWindow::createRobotDock() {
  auto* dock = new QDockWidget(tr("Robot"), this);
  dock->setObjectName(QStringLiteral("robotDock"));
  m_robotPanel = new RobotPanel(dock);
  dock->setWidget(m_robotPanel);
  addDockWidget(Qt::RightDockWidgetArea, dock);
  // A tab beside Parameters: the panel wants the column's full height.
  if (auto* parameters = findChild<QDockWidget*>(QStringLiteral("parametersDock")))
    tabifyDockWidget(parameters, dock);
  dock->hide();  // on demand (View > Robot)
  m_canvas->setRobotFootprint(m_robotPanel->profile().footprintRadius);

  connect(m_robotPanel, &RobotPanel::sendRequested, this, &MainWindow::sendPathToRobot);
  connect(m_robotPanel, &RobotPanel::profileChanged, this, [this](const RobotProfile& profile) {
    m_canvas->setRobotFootprint(profile.footprintRadius);
  });
  connect(m_robotPanel, &RobotPanel::poseChanged, this, [this](const Pose2& pose) {
    m_canvas->setRobotPose(pose);
    m_canvas->appendTrail({pose.x, pose.y});
    if (!m_trailToTracking.isActive())
      m_trailToTracking.start();
  });
  connect(m_robotPanel, &RobotPanel::missionCurrentChanged, m_canvas,
          &MapCanvas::setMissionCurrent);
  connect(m_robotPanel, &RobotPanel::missionStarted, this, [this] {
    m_canvas->clearTrail();
    m_trackingPanel->setDrivenTrail({});
  });
  connect(m_robotPanel, &RobotPanel::uploadFinished, this, [this](bool ok) {
    // A failed upload leaves the robot with its previous mission, and the canvas with its path.
    if (ok)
      m_canvas->setMissionPath(m_sendingPath);
    m_sendingPath.clear();
  });
  connect(m_robotPanel, &RobotPanel::linkStateChanged, this, [this](LinkState state) {
    if (state == LinkState::Disconnected)
      m_canvas->clearRobotPose();
  });
  connect(m_robotPanel, &RobotPanel::problem, this,
          [this](const QString& text) { statusBar()->showMessage(text, 15000); });

  // Replotting the tracking figure on every pose (10 Hz) is wasted work: a few times a second.
  m_trailToTracking.setSingleShot(true);
  m_trailToTracking.setInterval(400);
  connect(&m_trailToTracking, &QTimer::timeout, this, [this] {
    if (m_trackingPanel->isVisible())
      m_trackingPanel->setDrivenTrail(m_canvas->trail());
  });
}

bool MainWindow::sendPathToRobot() {
  const auto& plan = m_canvas->plan();
  if (!plan || !plan->result.ok() || plan->result.path.empty() || !plan->problem.map) {
    m_robotPanel->showProblem(tr("Not sent: there is no planned path. Plan one first (F5)."));
    return false;
  }
  if (!m_robotPanel->isOnline()) {
    m_robotPanel->showProblem(tr("Not sent: no robot online. Connect first."));
    return false;
  }
  const RobotProfile robot = m_robotPanel->profile();
  const double planned = plannedRobotRadius(*plan);
  if (robot.footprintRadius > planned + 1e-9) {
    const QString text =
        tr("The robot %1 covers a circle of radius %2 m, but the path was planned for a robot "
           "radius of %3 m (Parameters: robot-radius): it may lead the robot closer to obstacles "
           "than it fits. Send the path anyway?")
            .arg(QString::fromStdString(robot.name))
            .arg(robot.footprintRadius, 0, 'f', 2)
            .arg(planned, 0, 'f', 2);
    if (!m_prompter->askProceed(this, tr("Robot Larger Than Planned"), text, tr("Send Anyway"))) {
      m_robotPanel->note(tr("Not sent: the path was planned for a smaller robot."));
      return false;
    }
  }
  std::vector<mav::MissionItemInt> items;
  try {
    items = mav::missionFromPixelPath(*plan->problem.map, plan->result.path, kVehicleSystem,
                                      kVehicleComponent);
  } catch (const InputError& e) {
    m_robotPanel->showProblem(tr("Not sent: %1").arg(QString::fromUtf8(e.what())));
    return false;
  }
  if (!m_robotPanel->sendMission(std::move(items)))
    return false;
  m_sendingPath = plan->result.path;
  return true;
}

}  // namespace bd
