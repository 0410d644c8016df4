// SPDX-License-Identifier: MIT
// MainWindow: the Robot dock and what it shows elsewhere (the robot's pose, trail and current
// waypoint on the canvas, the trail on the tracking plot, problems in the status bar), and Send
// path with its footprint warning against the document's robot (Parameters > Robot).
#include <QDockWidget>
#include <QStatusBar>

#include "planner/core/input_error.h"
#include "planner/link/mission_items.h"
#include "planner/registry/planner_registry.h"
#include "planner/core/robot_footprint.h"
#include "widgets/canvas/map_canvas.h"
#include "widgets/document/document_robot.h"
#include "widgets/document/map_document.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/common/prompter.h"
#include "widgets/planning/plan_session.h"
#include "widgets/panels/parameters_panel.h"
#include "widgets/robot/robot_link.h"
#include "widgets/robot/robot_panel.h"
#include "widgets/tracking/tracking_panel.h"

namespace bd {

namespace {

// Metres between two pose reports (10 Hz) that no robot drives: the trail breaks there.
constexpr double kTrailJumpMetres = 1.0;

// The robot radius (metres) the plan's obstacles were inflated by; 0 for a planner without one.
double plannedRobotRadius(const PlanResponse& plan) {
  try {
    return robotFootprint(plan.problem.parameters).radius;
  } catch (const InputError&) {
    return 0.0;
  }
}

}  // namespace

void MainWindow::createRobotDock() {
  auto* dock = new QDockWidget(this);
  m_texts.bind([dock] { dock->setWindowTitle(tr("Robot")); });
  dock->setObjectName(QStringLiteral("robotDock"));
  m_robotLink = std::make_unique<RobotLink>();
  m_robotPanel = new RobotPanel(m_robotLink.get(), dock);
  dock->setWidget(m_robotPanel);
  addDockWidget(Qt::RightDockWidgetArea, dock);
  // A tab beside Parameters: the panel wants the column's full height.
  if (auto* parameters = findChild<QDockWidget*>(QStringLiteral("parametersDock")))
    tabifyDockWidget(parameters, dock);
  dock->hide();  // on demand (View > Robot)
  // One robot, the document's: the panel shows it, the canvas' marker has its radius.
  showDocumentRobot();
  connect(m_document, &MapDocument::parametersChanged, this, &MainWindow::showDocumentRobot);
  connect(m_robotPanel, &RobotPanel::changeRobotRequested, this, &MainWindow::showRobotSelector);

  connect(m_robotPanel, &RobotPanel::sendRequested, this, &MainWindow::sendPathToRobot);
  // The robot's reported latitude / longitude is drawn through the map's datum.
  const auto datumToLink = [this] { m_robotPanel->link()->setDatum(m_document->map().datum()); };
  connect(m_document, &MapDocument::datumChanged, this, datumToLink);
  connect(m_document, &MapDocument::mapReplaced, this, datumToLink);
  datumToLink();
  connect(m_robotPanel, &RobotPanel::startNeedsChoice, this, &MainWindow::askHowToRestart);
  connect(m_robotPanel, &RobotPanel::poseChanged, this, [this](const Pose2& pose) {
    // A jump no robot drives between two reports (a restart, a relocalisation, a gap in the
    // telemetry): the trail breaks rather than draw a line the robot never drove.
    if (m_robotPose && distance(Point2{m_robotPose->x, m_robotPose->y}, Point2{pose.x, pose.y}) >
                           kTrailJumpMetres)
      m_canvas->breakTrail();
    m_robotPose = pose;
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
    // The user chose "re-plan from here" and drive: the new mission starts once it is held.
    if (std::exchange(m_startAfterUpload, false) && ok)
      m_robotPanel->startMission();
  });
  connect(m_robotPanel, &RobotPanel::linkStateChanged, this, [this](LinkState state) {
    // Nothing of a vehicle no longer heard stays joined to what comes next: the trail breaks when
    // its heartbeat comes back (it may have restarted elsewhere) and when the link closes; the
    // current waypoint goes with the link.
    if (state == LinkState::Online || state == LinkState::Disconnected)
      m_canvas->breakTrail();
    if (state == LinkState::Disconnected) {
      m_canvas->clearRobotPose();
      m_canvas->setMissionCurrent(-1);
      m_robotPose.reset();
    }
  });
  // Another map: the path sent, its current waypoint and the trail were drawn on the old one.
  connect(m_document, &MapDocument::mapReplaced, this, [this] {
    m_canvas->setMissionPath({});
    m_canvas->clearTrail();
    m_robotPanel->forgetMission();
  });
  connect(m_robotPanel, &RobotPanel::problem, this,
          [this](const QString& text) { statusBar()->showMessage(text, 15000); });

  // Replotting the tracking figure on every pose (10 Hz) is wasted work: a few times a second.
  m_trailToTracking.setSingleShot(true);
  m_trailToTracking.setInterval(400);
  connect(&m_trailToTracking, &QTimer::timeout, this, [this] {
    if (m_trackingPanel->isVisible())
      m_trackingPanel->setDrivenTrail(m_canvas->currentTrail());
  });
}

void MainWindow::showDocumentRobot() {
  const DocumentRobot robot = documentRobot(*m_document);
  m_robotPanel->setRobotDescription(describeRobot(robot));
  m_canvas->setRobotFootprint(robot.radius);  // a point: the canvas' smallest marker
}

void MainWindow::showRobotSelector() {
  if (auto* dock = findChild<QDockWidget*>(QStringLiteral("parametersDock"))) {
    dock->show();
    dock->raise();
  }
  m_parametersPanel->focusRobotSelector();
}

// The question before a path goes to real hardware, or an empty string when none is needed: a
// point robot's path always asks, and so does a path planned for a smaller robot than the
// document's (a stale plan, or a planner without robot-radius).
QString MainWindow::footprintWarning(const DocumentRobot& robot, double planned) const {
  if (robot.isPoint())
    return tr(
        "The path was planned for a point robot; a real robot needs its footprint "
        "(Parameters > Robot). Send anyway?");
  if (planned + 1e-9 >= robot.radius)
    return {};
  return tr("The robot (%1) covers a circle of radius %2 m, but the path was planned for a robot "
            "radius of %3 m: it may lead the robot closer to obstacles than it fits. Plan again "
            "(F5) or send the path anyway?")
      .arg(robotDisplayName(robot))
      .arg(robot.radius, 0, 'f', 2)
      .arg(planned, 0, 'f', 2);
}

bool MainWindow::sendPathToRobot() {
  const auto& plan = m_session->current();
  if (!plan || !plan->result.ok() || plan->result.path.empty() || !plan->problem.map) {
    m_robotPanel->showProblem(tr("Not sent: there is no planned path. Plan one first (F5)."));
    return false;
  }
  if (!m_robotPanel->isOnline()) {
    m_robotPanel->showProblem(tr("Not sent: no robot online. Connect first."));
    return false;
  }
  const QString warning = footprintWarning(documentRobot(*m_document), plannedRobotRadius(*plan));
  if (!warning.isEmpty() && !m_prompter->askProceed(this, tr("Check the Robot's Footprint"),
                                                    warning, tr("Send Anyway"))) {
    m_robotPanel->note(tr("Not sent: the path was not planned for the robot's footprint."));
    return false;
  }
  const OccupancyGrid& map = *plan->problem.map;
  PathUpload upload;
  for (const Point2& p : plan->result.path)
    upload.worldPath.push_back(map.toWorld(p));
  upload.datum = map.datum();
  const QString autopilot = m_robotPanel->link()->vehicle().autopilot;
  if (!upload.datum && autopilot != QLatin1String("generic") && !autopilot.isEmpty()) {
    m_robotPanel->showProblem(
        tr("Not sent: %1 takes latitude / longitude waypoints, and this map has no geodetic "
           "datum. Give the map its place on the Earth (Edit > Geodetic Datum...) first.")
            .arg(autopilot == QLatin1String("px4") ? QStringLiteral("PX4")
                                                   : QStringLiteral("ArduPilot")));
    return false;
  }
  if (!m_robotPanel->sendPath(std::move(upload)))
    return false;
  m_sendingPath = plan->result.path;
  return true;
}

// Start after a stop, an emergency stop or the end of the mission: never a silent drive back to
// waypoint 1. Resume drives on from the waypoint it was heading for; re-plan moves the start to
// where the robot stands (an undoable edit), plans, sends, and starts the new mission; "from
// waypoint 1" is the old mission again, asked for by name.
void MainWindow::askHowToRestart(const QString& question) {
  const bool canResume = m_robotPanel->missionState() != mav::MissionState::Done;
  switch (m_prompter->askRestart(this, question, canResume)) {
    case Prompter::RestartChoice::Resume:
      m_robotPanel->resumeMission();
      break;
    case Prompter::RestartChoice::Restart:
      m_robotPanel->restartMission();
      break;
    case Prompter::RestartChoice::Replan:
      replanFromRobot();
      break;
    case Prompter::RestartChoice::Cancel:
      m_robotPanel->note(tr("Start cancelled: the robot stays where it is."));
      break;
  }
}

void MainWindow::replanFromRobot() {
  if (!m_robotPose) {
    m_robotPanel->showProblem(tr("Not re-planned: the robot has not reported where it is."));
    return;
  }
  const Point2 pixel = m_document->map().toPixel({m_robotPose->x, m_robotPose->y});
  if (!m_document->map().contains(pixel)) {
    m_robotPanel->showProblem(tr("Not re-planned: the robot stands outside the map."));
    return;
  }
  m_document->moveStart(pixel);
  m_replanThenDrive = true;
  m_robotPanel->note(tr("Re-planning from the robot's position (%1, %2)")
                         .arg(pixel.x, 0, 'f', 1)
                         .arg(pixel.y, 0, 'f', 1));
  plan();
}

// A plan asked for by replanFromRobot goes to the robot, and starts once it is held.
void MainWindow::sendReplannedPath(const PlanResponse& response) {
  if (!std::exchange(m_replanThenDrive, false))
    return;
  if (!response.result.ok()) {
    m_robotPanel->showProblem(tr("Re-planning from the robot's position failed: the robot stays."));
    return;
  }
  m_startAfterUpload = sendPathToRobot();
}

}  // namespace bd
