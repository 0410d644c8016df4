// SPDX-License-Identifier: MIT
// The Robot panel in the main window, against an in-process simulated robot over UDP (and TCP) on
// 127.0.0.1: the real Bulldozer planner plans map 4, the panel sends the path, the robot drives
// it, and the canvas shows its pose, trail and current waypoint. Waits are on signals and
// conditions with generous timeouts; nothing here measures time.
#include "widgets/robot/robot_panel.h"

#include <gtest/gtest.h>

#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QRadioButton>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>
#include <QToolButton>
#include <QUndoStack>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "planner/link/mission_items.h"
#include "planner/link/signing.h"
#include "tests/support/build_tree_qt.h"
#include "tests/support/free_port.h"
#include "tests/widgets/robot/udp_vehicle.h"
#include "tests/widgets/scripted_prompter.h"
#include "tests/widgets/test_window.h"
#include "transport/tcp_transport.h"
#include "widgets/canvas/map_canvas.h"
#include "widgets/document/map_document.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/planning/plan_controller.h"
#include "widgets/planning/plan_session.h"
#include "widgets/robot/robot_link.h"
#include "widgets/tracking/tracking_panel.h"

namespace bd {
namespace {

constexpr int kLong = 30000;  // ms: generous, for a loaded 2-core machine

class RobotPanelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    MainWindow::Options options = test::windowOptions(m_prompter, m_dir.path());
    options.plannerFactory = {};  // the real planners: Bulldozer on map 4
    m_window = std::make_unique<MainWindow>(options);
    m_window->resize(1400, 900);
    m_window->findChild<QDockWidget*>(QStringLiteral("robotDock"))->show();
    m_window->show();
    ASSERT_TRUE(m_window->openFile(test::qSourcePath("maps/map4.yaml")));
    // The application's robot, the P3-DX: the first plan keeps its 0.25 m footprint off walls.
    ASSERT_TRUE(waitForPlan(0.25));
    m_panel = m_window->robotPanel();
    m_port = test::freeUdpPort();
  }

  // Waits until the canvas shows a successful plan made with robot-radius `radius` (metres).
  bool waitForPlan(double radius) {
    return QTest::qWaitFor(
        [&] {
          const auto& plan = m_window->planSession()->current();
          if (!plan || !plan->result.ok() || m_window->planController()->isBusy())
            return false;
          const std::string planned = plan->problem.parameters.raw("robot-radius").value_or("0");
          return std::abs(std::stod(planned) - radius) < 1e-9;
        },
        kLong);
  }
  // Moves the goal and waits for the new plan: a path that differs from the one sent before.
  bool planToAnotherGoal() {
    const Path before = m_window->planSession()->current()->result.path;
    m_window->document()->moveGoal({20.5, 90.5});
    return QTest::qWaitFor(
        [&] {
          const auto& plan = m_window->planSession()->current();
          return plan && plan->result.ok() && !m_window->planController()->isBusy() &&
                 plan->result.path != before;
        },
        kLong);
  }
  // Sets robot-radius without an undo step and without waiting for the plan.
  void setRobotRadius(const std::string& radius) {
    ParameterSet parameters = m_window->document()->parameters();
    parameters.set("robot-radius", radius);
    m_window->document()->applyParameters(m_window->document()->plannerName(), parameters);
  }
  // Chooses a robot in the Parameters panel's Robot selector, as a user would ("point", "p3dx").
  void chooseRobot(const QString& key) {
    auto* selector = m_window->findChild<QComboBox*>(QStringLiteral("robotSelector"));
    ASSERT_NE(selector, nullptr);
    const int index = selector->findData(key);
    ASSERT_GE(index, 0);
    selector->setCurrentIndex(index);
    emit selector->activated(index);
  }
  QString robotText() const { return m_panel->robotText(); }

  // A robot standing on the map's start, facing down the map (towards the goal).
  // Twice real time: quick, and the mission still lasts seconds (Pause must find it driving).
  mav::VehicleOptions vehicleOptions() const {
    mav::VehicleOptions options;
    options.speedFactor = 2.0;
    const OccupancyGrid& map = m_window->document()->map();
    options.map = map;
    const Point2 start = map.toWorld(m_window->document()->start());
    options.initialPose = {start.x, start.y, -M_PI / 2};
    return options;
  }
  std::unique_ptr<VehicleLink> startVehicle() {
    auto vehicle = test::makeUdpVehicle(m_port, vehicleOptions());
    EXPECT_TRUE(vehicle->start());
    return vehicle;
  }
  LinkConfig udp() const {
    LinkConfig c;
    c.kind = LinkConfig::Kind::Udp;
    c.host = QStringLiteral("127.0.0.1");
    c.port = m_port;
    return c;
  }
  bool connectAndWaitOnline() {
    m_panel->connectTo(udp());
    return QTest::qWaitFor([&] { return m_panel->isOnline(); }, kLong);
  }
  QPushButton* button(const char* name) const {
    return m_panel->findChild<QPushButton*>(QLatin1String(name));
  }
  // Clicks Send path and waits for the upload's end; true when the robot accepted it.
  bool sendAndWait() {
    QSignalSpy finished(m_panel, &RobotPanel::uploadFinished);
    button("sendPath")->click();
    if (finished.isEmpty() && !finished.wait(kLong))
      return false;
    return finished.front().at(0).toBool();
  }
  // Waits for the end of `action`: 1 done (the vehicle's heartbeat showed it), 0 failed, -2 none
  // came.
  static int waitForAction(QSignalSpy& spy, mav::Action action) {
    for (int seen = 0;; ++seen) {
      if (seen >= spy.count() && !spy.wait(kLong))
        return -2;
      if (spy.at(seen).at(0).toInt() == static_cast<int>(action))
        return spy.at(seen).at(1).toBool() ? 1 : 0;
    }
  }
  const Path& plannedPath() const { return m_window->planSession()->current()->result.path; }

  QTemporaryDir m_dir;
  test::ScriptedPrompter m_prompter;
  std::unique_ptr<MainWindow> m_window;
  RobotPanel* m_panel = nullptr;
  quint16 m_port = 0;
};

TEST_F(RobotPanelTest, SendsThePlannedPathAndTheRobotDrivesIt) {
  auto vehicle = startVehicle();
  ASSERT_TRUE(connectAndWaitOnline()) << m_panel->stateText().toStdString();
  EXPECT_TRUE(m_panel->stateText().startsWith(QLatin1String("Online")));

  // Planned for the document's robot, the P3-DX: it goes without a question.
  m_prompter.proceedAnswer = false;
  ASSERT_TRUE(sendAndWait()) << m_panel->errorText().toStdString();
  EXPECT_TRUE(m_prompter.warnings.isEmpty()) << m_prompter.warnings.join('\n').toStdString();
  const Path path = plannedPath();
  const auto* progress = m_panel->findChild<QProgressBar*>(QStringLiteral("uploadProgress"));
  EXPECT_EQ(progress->maximum(), static_cast<int>(path.size()));
  EXPECT_EQ(progress->value(), progress->maximum());
  // The robot holds the path, converted to its frame, waypoint by waypoint.
  const OccupancyGrid& map = m_window->document()->map();
  const auto expected = mav::missionFromPixelPath(map, path, 1, 1);
  const auto& stored = vehicle->vehicle().mission();
  ASSERT_EQ(stored.size(), expected.size());
  for (std::size_t i = 0; i < stored.size(); ++i) {
    EXPECT_EQ(stored[i].seq, expected[i].seq);
    EXPECT_EQ(stored[i].x, expected[i].x) << i;
    EXPECT_EQ(stored[i].y, expected[i].y) << i;
    EXPECT_EQ(stored[i].frame, mav::MAV_FRAME_LOCAL_NED);
    EXPECT_LT(distance(mav::worldPointOf(stored[i]), map.toWorld(path[i])), 1e-4) << i;
  }

  // Start: the pose marker moves away from the start and the trail grows on the canvas.
  QSignalSpy commands(m_panel, &RobotPanel::actionFinished);
  MapCanvas* canvas = m_window->canvas();
  ASSERT_TRUE(QTest::qWaitFor([&] { return canvas->robotPose().has_value(); }, kLong));
  const Pose2 before = *canvas->robotPose();
  button("startMission")->click();
  EXPECT_EQ(waitForAction(commands, mav::Action::Start), 1) << m_panel->errorText().toStdString();
  EXPECT_EQ(m_panel->missionState(), mav::MissionState::Running);
  ASSERT_TRUE(QTest::qWaitFor(
      [&] {
        const Pose2 p = *canvas->robotPose();
        return std::hypot(p.x - before.x, p.y - before.y) > 0.3 && canvas->trail().size() > 20;
      },
      kLong));
  // The trail is what the robot reported: it starts near the start and lies on the map.
  EXPECT_LT(distance(canvas->trail().front(), {before.x, before.y}), 0.3);
  for (const Point2& p : canvas->trail())
    EXPECT_TRUE(map.contains(map.toPixel(p)));
  ASSERT_TRUE(QTest::qWaitFor([&] { return canvas->missionCurrent() >= 1; }, kLong));
  EXPECT_TRUE(m_panel->findChild<QLabel*>(QStringLiteral("missionCurrent"))
                  ->text()
                  .contains(QStringLiteral("of %1").arg(path.size())));

  // Pause and Continue reach the robot and are acknowledged.
  button("pauseMission")->click();
  EXPECT_EQ(waitForAction(commands, mav::Action::Pause), 1);
  EXPECT_EQ(m_panel->missionState(), mav::MissionState::Paused);
  EXPECT_FALSE(button("pauseMission")->isEnabled());
  EXPECT_TRUE(button("continueMission")->isEnabled());
  EXPECT_EQ(vehicle->vehicle().mode(), mav::VehicleMode::Paused);
  commands.clear();
  button("continueMission")->click();
  EXPECT_EQ(waitForAction(commands, mav::Action::Continue), 1);
  EXPECT_EQ(vehicle->vehicle().mode(), mav::VehicleMode::Driving);

  // Emergency stop from the window (the toolbar's action) is acknowledged and stops the robot.
  QAction* emergency = m_window->findChild<QAction*>(QStringLiteral("emergencyStop"));
  ASSERT_NE(emergency, nullptr);
  ASSERT_TRUE(emergency->isEnabled());
  emergency->trigger();
  EXPECT_EQ(waitForAction(commands, mav::Action::EmergencyStop), 1);
  EXPECT_EQ(vehicle->vehicle().mode(), mav::VehicleMode::EmergencyStopped);
  EXPECT_EQ(m_panel->missionState(), mav::MissionState::EStopped);
  EXPECT_TRUE(m_panel->logText().contains(QStringLiteral("Emergency stop done")));
  EXPECT_TRUE(m_panel->missionText().contains(QStringLiteral("Emergency-stopped")));
  EXPECT_TRUE(button("startMission")->isEnabled());
  EXPECT_FALSE(button("pauseMission")->isEnabled());
  // The log shows both directions of the upload.
  EXPECT_TRUE(m_panel->logText().contains(QStringLiteral("MISSION_COUNT")));
  EXPECT_TRUE(m_panel->logText().contains(QStringLiteral("MISSION_ACK")));
}

// As to ArduPilot SITL's TCP 5760: the robot listens, the panel connects, chosen as a user does.
TEST_F(RobotPanelTest, ConnectsOverTcpToARobotListeningAndSendsThePath) {
  const quint16 port = test::freeTcpPort();
  VehicleLink vehicle(vehicleOptions(),
                      std::make_unique<TcpTransport>(TcpTransport::Role::Listen,
                                                     QStringLiteral("127.0.0.1"), port));
  ASSERT_TRUE(vehicle.start());
  auto* tcp = m_panel->findChild<QRadioButton*>(QStringLiteral("tcpChoice"));
  auto* address = m_panel->findChild<QLineEdit*>(QStringLiteral("tcpAddress"));
  ASSERT_NE(tcp, nullptr);
  ASSERT_NE(address, nullptr);
  EXPECT_EQ(address->text(), QStringLiteral("127.0.0.1:5760"));
  tcp->click();
  EXPECT_TRUE(address->isEnabled());
  EXPECT_FALSE(m_panel->findChild<QLineEdit*>(QStringLiteral("udpAddress"))->isEnabled());
  address->setText(QStringLiteral("nowhere"));
  button("connectLink")->click();
  EXPECT_TRUE(m_panel->errorText().contains(QStringLiteral("'nowhere' is not a TCP address")))
      << m_panel->errorText().toStdString();
  EXPECT_FALSE(m_panel->isConnected());

  address->setText(QStringLiteral("127.0.0.1:%1").arg(port));
  LinkConfig config;
  ASSERT_TRUE(m_panel->linkConfig(&config));
  EXPECT_EQ(config.kind, LinkConfig::Kind::Tcp);
  EXPECT_EQ(config.port, port);
  button("connectLink")->click();
  ASSERT_TRUE(QTest::qWaitFor([&] { return m_panel->isOnline(); }, kLong))
      << m_panel->stateText().toStdString();
  EXPECT_FALSE(address->isEnabled());
  m_prompter.proceedAnswer = false;
  ASSERT_TRUE(sendAndWait()) << m_panel->errorText().toStdString();
  EXPECT_EQ(vehicle.vehicle().mission().size(), plannedPath().size());
  EXPECT_TRUE(m_panel->logText().contains(QStringLiteral("tcp 127.0.0.1:%1").arg(port)));
}

// #11: one robot. A point robot's path never reaches real hardware without a question.
TEST_F(RobotPanelTest, APointRobotsPathIsSentOnlyAfterTheWarning) {
  auto vehicle = startVehicle();
  ASSERT_TRUE(connectAndWaitOnline());
  chooseRobot(QStringLiteral("point"));
  ASSERT_TRUE(waitForPlan(0.0));
  // Cancelling the warning sends nothing.
  m_prompter.proceedAnswer = false;
  button("sendPath")->click();
  ASSERT_EQ(m_prompter.warnings.size(), 1);
  EXPECT_TRUE(m_prompter.warnings.front().contains(QStringLiteral("point robot")))
      << m_prompter.warnings.front().toStdString();
  EXPECT_FALSE(m_panel->uploadBusy());
  EXPECT_FALSE(m_panel->logText().contains(QStringLiteral("MISSION_COUNT")));
  EXPECT_TRUE(vehicle->vehicle().mission().empty());

  // Going ahead sends it.
  m_prompter.proceedAnswer = true;
  ASSERT_TRUE(sendAndWait()) << m_panel->errorText().toStdString();
  EXPECT_EQ(m_prompter.warnings.size(), 2);
  EXPECT_EQ(vehicle->vehicle().mission().size(), plannedPath().size());
}

// A plan made for a smaller robot than the document's (here: the robot grew, the new plan is not
// in yet) asks before it is sent.
TEST_F(RobotPanelTest, AStalePlanForASmallerRobotIsSentOnlyAfterTheWarning) {
  setRobotRadius("0.1");
  ASSERT_TRUE(waitForPlan(0.1));
  auto vehicle = startVehicle();
  ASSERT_TRUE(connectAndWaitOnline());
  m_prompter.proceedAnswer = false;
  chooseRobot(QStringLiteral("p3dx"));  // replans in the background; the 0.1 m plan is shown
  EXPECT_FALSE(m_window->sendPathToRobot());
  ASSERT_EQ(m_prompter.warnings.size(), 1);
  EXPECT_TRUE(m_prompter.warnings.front().contains(QStringLiteral("0.25")));
  EXPECT_TRUE(m_prompter.warnings.front().contains(QStringLiteral("0.10")));
  EXPECT_FALSE(m_panel->uploadBusy());
  // Once the plan for the P3-DX is in, it goes without a question.
  ASSERT_TRUE(waitForPlan(0.25));
  ASSERT_TRUE(sendAndWait()) << m_panel->errorText().toStdString();
  EXPECT_EQ(m_prompter.warnings.size(), 1);
  EXPECT_EQ(vehicle->vehicle().mission().size(), plannedPath().size());
}

// The Robot panel shows the document's robot: the Parameters' selector chooses it, undo included.
TEST_F(RobotPanelTest, TheRobotTextFollowsTheParametersRobotAndUndo) {
  EXPECT_TRUE(robotText().contains(QStringLiteral("Pioneer 3-DX"))) << robotText().toStdString();
  EXPECT_TRUE(robotText().contains(QStringLiteral("radius 0.25 m")));
  EXPECT_TRUE(robotText().contains(QStringLiteral("clearance 0.10 m")));
  EXPECT_DOUBLE_EQ(m_window->canvas()->robotFootprint(), 0.25);
  EXPECT_EQ(m_panel->findChild<QComboBox*>(QStringLiteral("robotProfile")), nullptr);

  chooseRobot(QStringLiteral("point"));
  EXPECT_TRUE(robotText().contains(QStringLiteral("Point robot"))) << robotText().toStdString();
  EXPECT_DOUBLE_EQ(m_window->canvas()->robotFootprint(), 0.0);

  m_window->document()->undoStack()->undo();
  EXPECT_TRUE(robotText().contains(QStringLiteral("Pioneer 3-DX"))) << robotText().toStdString();
  EXPECT_DOUBLE_EQ(m_window->canvas()->robotFootprint(), 0.25);

  setRobotRadius("0.4");  // a radius no profile has
  EXPECT_TRUE(robotText().contains(QStringLiteral("Custom, radius 0.40 m")))
      << robotText().toStdString();

  // Change... brings the Parameters dock (a tab behind the Robot dock) to the front.
  auto* parameters = m_window->findChild<QDockWidget*>(QStringLiteral("parametersDock"));
  button("changeRobot")->click();
  EXPECT_TRUE(QTest::qWaitFor([&] { return !parameters->visibleRegion().isEmpty(); }, kLong));
}

TEST_F(RobotPanelTest, ALostLinkShowsInThePanelAndTheStatusBar) {
  auto vehicle = startVehicle();
  ASSERT_TRUE(connectAndWaitOnline());
  EXPECT_TRUE(m_panel->errorText().isEmpty());
  vehicle->transport().close();  // the robot falls silent: no heartbeat any more
  ASSERT_TRUE(QTest::qWaitFor(
      [&] { return m_panel->errorText().contains(QLatin1String("Link lost")); }, kLong));
  EXPECT_FALSE(m_panel->isOnline());
  EXPECT_TRUE(m_window->statusBar()->currentMessage().contains(QLatin1String("Link lost")));
  EXPECT_FALSE(button("sendPath")->isEnabled());
  // Still connected: the emergency stop stays available.
  EXPECT_TRUE(m_panel->emergencyStopAction()->isEnabled());
}

TEST_F(RobotPanelTest, AFailedUploadSaysTheRobotKeepsItsPreviousPath) {
  auto vehicle = startVehicle();
  ASSERT_TRUE(connectAndWaitOnline());
  m_prompter.proceedAnswer = true;
  ASSERT_TRUE(sendAndWait());
  const auto first = vehicle->vehicle().mission();
  ASSERT_TRUE(planToAnotherGoal());
  // The robot goes silent just after the request leaves: the handshake times out.
  QSignalSpy finished(m_panel, &RobotPanel::uploadFinished);
  vehicle->transport().close();
  m_window->sendPathToRobot();
  ASSERT_TRUE(finished.wait(kLong));
  EXPECT_FALSE(finished.front().at(0).toBool());
  EXPECT_TRUE(m_panel->errorText().contains(QLatin1String("keeps its previous path")))
      << m_panel->errorText().toStdString();
  EXPECT_EQ(vehicle->vehicle().mission(), first);  // the first path, item for item
}

TEST_F(RobotPanelTest, CancelEndsAnUploadInFlight) {
  auto vehicle = startVehicle();
  ASSERT_TRUE(connectAndWaitOnline());
  m_prompter.proceedAnswer = true;
  ASSERT_TRUE(sendAndWait());
  const auto first = vehicle->vehicle().mission();
  ASSERT_TRUE(planToAnotherGoal());
  // A silent robot keeps the upload waiting for its handshake, long enough to cancel it.
  vehicle->transport().close();
  QSignalSpy finished(m_panel, &RobotPanel::uploadFinished);
  ASSERT_TRUE(m_window->sendPathToRobot());
  EXPECT_TRUE(m_panel->uploadBusy());
  QPushButton* cancel = button("cancelUpload");
  EXPECT_TRUE(cancel->isEnabled());
  cancel->click();
  ASSERT_TRUE(finished.wait(kLong));
  EXPECT_FALSE(finished.front().at(0).toBool());
  // Cancelled, not timed out.
  EXPECT_TRUE(finished.front().at(1).toString().contains(QLatin1String("cancelled")))
      << finished.front().at(1).toString().toStdString();
  EXPECT_TRUE(m_panel->errorText().contains(QLatin1String("keeps its previous path")));
  EXPECT_FALSE(cancel->isEnabled());
  EXPECT_EQ(vehicle->vehicle().mission(), first);  // the first path, item for item
}

TEST_F(RobotPanelTest, EmergencyStopIsEnabledWheneverConnectedAndTheLinkRunsOffTheGuiThread) {
  QAction* emergency = m_panel->emergencyStopAction();
  EXPECT_FALSE(emergency->isEnabled());
  EXPECT_EQ(emergency->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_Space));
  EXPECT_NE(m_window->findChild<QToolButton*>(QStringLiteral("emergencyToolButton")), nullptr);
  // No robot at all: connected (listening), waiting for a heartbeat, and the stop is available.
  QSignalSpy states(m_panel, &RobotPanel::linkStateChanged);
  // The session's signals, emitted in the worker, reach the GUI thread's objects in the GUI thread.
  std::vector<const QThread*> emittedIn;
  QObject::connect(
      m_panel->link(), &RobotLink::stateChanged, m_panel,
      [&](LinkState, const QString&) { emittedIn.push_back(QThread::currentThread()); },
      Qt::DirectConnection);
  m_panel->connectTo(udp());
  ASSERT_TRUE(
      QTest::qWaitFor([&] { return m_panel->state() == LinkState::WaitingForVehicle; }, kLong));
  ASSERT_FALSE(emittedIn.empty());
  for (const QThread* thread : emittedIn)
    EXPECT_EQ(thread, QThread::currentThread());
  EXPECT_TRUE(emergency->isEnabled());
  EXPECT_FALSE(button("sendPath")->isEnabled());
  QThread* worker = m_window->robotLink()->workerThread();
  EXPECT_NE(worker, QThread::currentThread());
  EXPECT_TRUE(worker->isRunning());
  m_panel->disconnectLink();
  ASSERT_TRUE(QTest::qWaitFor([&] { return m_panel->state() == LinkState::Disconnected; }, kLong));
  EXPECT_FALSE(emergency->isEnabled());
  EXPECT_TRUE(button("connectLink")->isEnabled());
}

// After an emergency stop Start asks, and the robot does not move until the user chooses: resume
// drives on from the waypoint it was heading for (never back to waypoint 1); re-plan moves the
// start to the robot (one undo step), plans with the real planner, sends and starts that path.
// The robot is an ArduPilot Rover (global waypoints through map 4's datum, AUTO and arm).
TEST_F(RobotPanelTest, AfterAnEmergencyStopStartAsksAndNeverDrivesBackUnasked) {
  mav::VehicleOptions options = vehicleOptions();
  options.autopilot = mav::Autopilot::ArduPilot;
  options.datum = m_window->document()->map().datum();
  ASSERT_TRUE(options.datum.has_value());
  options.speedFactor = 3.0;
  auto vehicle = test::makeUdpVehicle(m_port, options);
  ASSERT_TRUE(vehicle->start());
  ASSERT_TRUE(connectAndWaitOnline());
  ASSERT_TRUE(
      QTest::qWaitFor([&] { return m_panel->vehicleText().startsWith(QLatin1String("ArduPilot")); },
                      kLong))
      << m_panel->vehicleText().toStdString();
  ASSERT_TRUE(sendAndWait()) << m_panel->errorText().toStdString();
  EXPECT_EQ(m_panel->missionState(), mav::MissionState::Ready);
  QSignalSpy actions(m_panel, &RobotPanel::actionFinished);
  button("startMission")->click();
  ASSERT_EQ(waitForAction(actions, mav::Action::Start), 1) << m_panel->errorText().toStdString();
  EXPECT_TRUE(vehicle->vehicle().armed());
  MapCanvas* canvas = m_window->canvas();
  ASSERT_TRUE(QTest::qWaitFor([&] { return canvas->missionCurrent() >= 2; }, kLong));
  m_panel->emergencyStop();
  ASSERT_EQ(waitForAction(actions, mav::Action::EmergencyStop), 1);
  EXPECT_EQ(m_panel->missionState(), mav::MissionState::EStopped);
  const int stoppedBefore = canvas->missionCurrent();
  const Pose2 stoppedAt = vehicle->vehicle().pose();

  // Start asks; cancelled, the robot stays.
  m_prompter.restartAnswer = Prompter::RestartChoice::Cancel;
  button("startMission")->click();
  ASSERT_TRUE(QTest::qWaitFor([&] { return !m_prompter.restartQuestions.isEmpty(); }, kLong));
  EXPECT_TRUE(m_prompter.restartQuestions.front().contains(
      QStringLiteral("Resume from waypoint %1").arg(stoppedBefore + 1)))
      << m_prompter.restartQuestions.front().toStdString();
  EXPECT_TRUE(m_prompter.lastCanResume);
  QTest::qWait(1500);
  EXPECT_LT(distance({vehicle->vehicle().pose().x, vehicle->vehicle().pose().y},
                     {stoppedAt.x, stoppedAt.y}),
            1e-9);
  EXPECT_FALSE(vehicle->vehicle().armed());

  // Resume: on from the waypoint it was heading for.
  m_prompter.restartAnswer = Prompter::RestartChoice::Resume;
  actions.clear();
  button("startMission")->click();
  ASSERT_EQ(waitForAction(actions, mav::Action::Resume), 1) << m_panel->errorText().toStdString();
  EXPECT_EQ(m_panel->missionState(), mav::MissionState::Running);
  ASSERT_TRUE(QTest::qWaitFor(
      [&] {
        const Pose2 p = vehicle->vehicle().pose();
        return distance({p.x, p.y}, {stoppedAt.x, stoppedAt.y}) > 0.2;
      },
      kLong));
  EXPECT_GE(canvas->missionCurrent(), stoppedBefore);

  // Re-plan from here: the start marker moves to the robot, the new path starts there.
  m_panel->emergencyStop();
  ASSERT_EQ(waitForAction(actions, mav::Action::EmergencyStop), 1);
  const Pose2 here = vehicle->vehicle().pose();
  m_prompter.restartAnswer = Prompter::RestartChoice::Replan;
  actions.clear();
  button("startMission")->click();
  // The first Start is the question; the one after the new path's upload drives.
  ASSERT_TRUE(QTest::qWaitFor(
      [&] {
        for (const auto& args : actions)
          if (args.at(0).toInt() == static_cast<int>(mav::Action::Start) && args.at(1).toBool())
            return true;
        return false;
      },
      kLong))
      << m_panel->errorText().toStdString();
  EXPECT_EQ(m_panel->missionState(), mav::MissionState::Running);
  const OccupancyGrid& map = m_window->document()->map();
  const Point2 start = map.toWorld(m_window->document()->start());
  EXPECT_LT(distance(start, {here.x, here.y}), map.resolution());
  EXPECT_EQ(m_window->findChild<QUndoStack*>()->undoText(), QStringLiteral("Move Start"));
  // The vehicle's mission is the new path: its first waypoint is where the robot stood.
  const std::vector<Point2> held =
      mav::decodeMissionPath(vehicle->vehicle().mission(), vehicle->vehicle().missionEncoding());
  ASSERT_FALSE(held.empty());
  EXPECT_LT(distance(held.front(), {here.x, here.y}), 0.05);
}

// The panel's signing key: the robot signs with the owner's key; with another key the station
// hears no vehicle, with the owner's it goes online and the path arrives; a key file others may
// read is refused before anything is sent.
TEST_F(RobotPanelTest, ASignedRobotIsReachedOnlyWithItsKey) {
  const std::string owner = m_dir.filePath(QStringLiteral("owner.key")).toStdString();
  const std::string other = m_dir.filePath(QStringLiteral("other.key")).toStdString();
  mav::writeNewKeyFile(owner);
  mav::writeNewKeyFile(other);
  auto vehicle = test::makeUdpVehicle(m_port, vehicleOptions());
  vehicle->setSigning(mav::readKeyFile(owner));
  ASSERT_TRUE(vehicle->start());
  m_panel->setSigningKeyFile(QString::fromStdString(other));
  m_panel->connectTo(udp());
  QTest::qWait(2500);  // several of the robot's heartbeats: none verifies with the other key
  EXPECT_FALSE(m_panel->isOnline());
  m_panel->disconnectLink();
  ASSERT_TRUE(QTest::qWaitFor([&] { return !m_panel->isConnected(); }, kLong));
  m_panel->setSigningKeyFile(QString::fromStdString(owner));
  ASSERT_TRUE(connectAndWaitOnline()) << m_panel->stateText().toStdString();
  m_prompter.proceedAnswer = true;
  ASSERT_TRUE(sendAndWait()) << m_panel->errorText().toStdString();
  EXPECT_EQ(vehicle->vehicle().mission().size(), plannedPath().size());
  m_panel->disconnectLink();
  ASSERT_TRUE(QTest::qWaitFor([&] { return !m_panel->isConnected(); }, kLong));
  // A key file others may read is refused: nothing is opened.
  std::filesystem::permissions(owner, std::filesystem::perms::others_read,
                               std::filesystem::perm_options::add);
  m_panel->connectTo(udp());
  EXPECT_TRUE(m_panel->errorText().contains(QStringLiteral("readable by others")))
      << m_panel->errorText().toStdString();
  QTest::qWait(300);
  EXPECT_FALSE(m_panel->isConnected());
}

TEST_F(RobotPanelTest, TheDrivenTrailReachesTheTrackingPlot) {
  auto vehicle = startVehicle();
  m_window->findChild<QDockWidget*>(QStringLiteral("trackingDock"))->show();
  ASSERT_TRUE(connectAndWaitOnline());
  m_prompter.proceedAnswer = true;
  ASSERT_TRUE(sendAndWait());
  button("startMission")->click();
  TrackingPanel* tracking = m_window->trackingPanel();
  ASSERT_TRUE(QTest::qWaitFor([&] { return tracking->drivenTrailSize() > 10; }, kLong));
  EXPECT_LE(tracking->drivenTrailSize(), static_cast<int>(m_window->canvas()->trail().size()));
}

}  // namespace
}  // namespace bd
