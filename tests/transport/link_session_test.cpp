// SPDX-License-Identifier: MIT
// LinkSession against an in-process vehicle (the planner's MissionReceiver, or the simulator's
// VehicleLink) over a pseudo-terminal serial line, through the fault relay, over UDP and over TCP:
// states, uploads, commands, telemetry, a lost device or connection, and a session living in a
// worker thread.
#include "transport/link_session.h"

#include <gtest/gtest.h>

#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>
#include <QUdpSocket>
#include <cmath>
#include <numbers>

#include "planner/link/command_client.h"
#include "planner/link/mission_control.h"
#include "planner/link/mission_items.h"
#include "planner/link/mission_uploader.h"
#include "tests/support/free_port.h"
#include "tests/support/transport/fault_relay.h"
#include "tests/support/transport/test_vehicle.h"
#include "tests/support/transport/transport_test_support.h"
#include "transport/pty_master_transport.h"
#include "transport/serial_transport.h"
#include "transport/tcp_transport.h"
#include "transport/udp_transport.h"
#include "transport/vehicle_link.h"

namespace bd {
namespace {

using test::freeTcpPort;
using test::freeUdpPort;
using test::TestVehicle;
using test::waitFor;

LinkConfig udpConfig(quint16 port) {
  LinkConfig c;
  c.kind = LinkConfig::Kind::Udp;
  c.port = port;
  return c;
}

LinkConfig tcpConfig(quint16 port) {
  LinkConfig c;
  c.kind = LinkConfig::Kind::Tcp;
  c.port = port;
  return c;
}

// The simulator's vehicle listening on TCP 127.0.0.1:port, as `bulldozer-robot-sim --tcp-listen`.
std::unique_ptr<VehicleLink> tcpVehicle(quint16 port) {
  auto vehicle = std::make_unique<VehicleLink>(
      mav::VehicleOptions{}, std::make_unique<TcpTransport>(TcpTransport::Role::Listen,
                                                            QStringLiteral("127.0.0.1"), port));
  EXPECT_TRUE(vehicle->start());
  return vehicle;
}

LinkConfig serialConfig(const QString& device, int baud = 115200) {
  LinkConfig c;
  c.kind = LinkConfig::Kind::Serial;
  c.device = device;
  c.baud = baud;
  return c;
}

std::vector<mav::MissionItemInt> missionOf(int n) {
  std::vector<Point2> path;
  for (int i = 0; i < n; ++i)
    path.push_back({0.25 * i - 3.1234567, 0.1 * std::sin(0.3 * i) + 7.0000123});
  return mav::missionFromWorldPath(path, 1, 1);
}

// Uploads an n-waypoint mission over an Online session: accepted, and `held()` is it exactly.
template <typename Held>
void expectUploadArrivesExact(LinkSession& session, int n, Held held) {
  QSignalSpy finished(&session, &LinkSession::uploadFinished);
  const auto mission = missionOf(n);
  session.sendMission(mission);
  ASSERT_TRUE(waitFor([&] { return finished.count() == 1; }));
  EXPECT_TRUE(finished.at(0).at(0).toBool()) << finished.at(0).at(1).toString().toStdString();
  EXPECT_EQ(held(), mission);
}

// The vehicle at a pty master, the session on its slave path.
struct SerialBench {
  PtyMasterTransport cable;
  std::optional<TestVehicle> vehicle;
  LinkSession session;
  explicit SerialBench(mav::ReceiverOptions options = {}) {
    EXPECT_TRUE(cable.open());
    vehicle.emplace(cable, options);
  }
  void connect() { session.connectLink(serialConfig(cable.slavePath())); }
};

TEST(LinkSession, GoesOnlineOnAVehicleHeartbeatAndWaitsAgainWhenTheyStop) {
  SerialBench bench;
  QSignalSpy states(&bench.session, &LinkSession::stateChanged);
  bench.connect();
  ASSERT_TRUE(waitFor([&] { return bench.session.state() == LinkState::Online; }));
  ASSERT_TRUE(waitFor([&] { return bench.vehicle->count<mav::Heartbeat>() >= 1; }));
  const auto* hb = std::get_if<mav::Heartbeat>(&bench.vehicle->received().front());
  ASSERT_NE(hb, nullptr);
  EXPECT_EQ(hb->type, mav::MAV_TYPE_GCS);
  bench.vehicle->setHeartbeats(false);
  ASSERT_TRUE(waitFor([&] { return bench.session.state() == LinkState::WaitingForVehicle; }));
  ASSERT_GE(states.count(), 4);  // Connecting, WaitingForVehicle, Online, WaitingForVehicle
  EXPECT_EQ(states.at(0).at(0).value<LinkState>(), LinkState::Connecting);
  EXPECT_EQ(states.at(1).at(0).value<LinkState>(), LinkState::WaitingForVehicle);
  EXPECT_EQ(states.at(2).at(0).value<LinkState>(), LinkState::Online);
  EXPECT_TRUE(states.at(3).at(1).toString().contains(QStringLiteral("no vehicle heartbeat")));
  EXPECT_GE(bench.session.stats().heartbeatAge, 3.0);
}

// A gimbal's or a companion computer's HEARTBEAT (autopilot MAV_AUTOPILOT_INVALID) is not the
// vehicle: the session waits for an autopilot's and says once what it ignored.
TEST(LinkSession, AGimbalsHeartbeatIsNotTheVehicle) {
  SerialBench bench;
  bench.vehicle->setHeartbeats(false);
  QSignalSpy log(&bench.session, &LinkSession::logLine);
  bench.connect();
  mav::Heartbeat gimbal;
  gimbal.type = mav::MAV_TYPE_GIMBAL;
  gimbal.autopilot = mav::MAV_AUTOPILOT_INVALID;
  for (int i = 0; i < 3; ++i) {
    bench.vehicle->send(gimbal);
    QTest::qWait(100);
  }
  EXPECT_EQ(bench.session.state(), LinkState::WaitingForVehicle);
  QStringList lines;
  for (const auto& args : log)
    lines << args.at(0).toString();
  EXPECT_EQ(lines.filter(QStringLiteral("is not a vehicle's")).size(), 1)
      << lines.join('\n').toStdString();
  bench.vehicle->setHeartbeats(true);
  ASSERT_TRUE(waitFor([&] { return bench.session.state() == LinkState::Online; }));
  EXPECT_EQ(bench.session.vehicle().autopilot, QStringLiteral("generic"));
}

TEST(LinkSession, UploadsAMissionThatArrivesExact) {
  SerialBench bench;
  QSignalSpy progress(&bench.session, &LinkSession::uploadProgress);
  QSignalSpy finished(&bench.session, &LinkSession::uploadFinished);
  QSignalSpy log(&bench.session, &LinkSession::logLine);
  bench.connect();
  ASSERT_TRUE(waitFor([&] { return bench.session.state() == LinkState::Online; }));
  const auto mission = missionOf(40);
  bench.session.sendMission(mission);
  ASSERT_TRUE(waitFor([&] { return finished.count() == 1; }));
  EXPECT_TRUE(finished.at(0).at(0).toBool()) << finished.at(0).at(1).toString().toStdString();
  EXPECT_EQ(bench.vehicle->receiver().mission(), mission);
  EXPECT_EQ(progress.last().at(0).toInt(), 40);
  EXPECT_EQ(progress.last().at(1).toInt(), 40);
  EXPECT_FALSE(bench.session.uploadBusy());
  QStringList lines;
  for (const auto& args : log)
    lines << args.at(0).toString();
  EXPECT_TRUE(lines.contains(QStringLiteral("-> MISSION_COUNT count=40")))
      << lines.join('\n').toStdString();
  EXPECT_TRUE(lines.contains(QStringLiteral("<- MISSION_ACK MAV_MISSION_ACCEPTED (0)")));
  EXPECT_TRUE(lines.filter(QStringLiteral("-> MISSION_ITEM_INT seq=39")).size() >= 1);
  EXPECT_TRUE(lines.filter(QStringLiteral("HEARTBEAT")).isEmpty());  // periodic: summarised
}

TEST(LinkSession, ASilentVehicleFailsTheUploadWithItsTimeout) {
  SerialBench bench;
  bench.vehicle->setAnswering(false);
  mav::UploadOptions options;
  options.handshakeTimeout = 100;
  options.maxRetries = 2;
  bench.session.setUploadOptions(options);
  QSignalSpy finished(&bench.session, &LinkSession::uploadFinished);
  bench.connect();
  bench.session.sendMission(missionOf(5));
  ASSERT_TRUE(waitFor([&] { return finished.count() == 1; }));
  EXPECT_FALSE(finished.at(0).at(0).toBool());
  EXPECT_TRUE(finished.at(0).at(1).toString().startsWith(QStringLiteral("timeout")))
      << finished.at(0).at(1).toString().toStdString();
  EXPECT_EQ(bench.vehicle->count<mav::MissionCount>(), 3);  // first try and two retries
}

TEST(LinkSession, RefusesAnUploadWhenNotConnected) {
  LinkSession session;
  QSignalSpy finished(&session, &LinkSession::uploadFinished);
  session.sendMission(missionOf(3));
  ASSERT_EQ(finished.count(), 1);
  EXPECT_FALSE(finished.at(0).at(0).toBool());
  EXPECT_EQ(finished.at(0).at(1).toString(), QStringLiteral("not connected"));
}

TEST(LinkSession, ReportsAnOpenFailureAsDisconnectedWithTheReason) {
  QTemporaryDir dir;
  LinkSession session;
  QSignalSpy states(&session, &LinkSession::stateChanged);
  session.connectLink(serialConfig(dir.filePath(QStringLiteral("ttyNone"))));
  EXPECT_EQ(session.state(), LinkState::Disconnected);
  ASSERT_EQ(states.count(), 2);  // Connecting, Disconnected
  EXPECT_TRUE(states.at(1).at(1).toString().contains(QStringLiteral("ttyNone")));
}

// An action is done when the vehicle's heartbeat shows it, not on a COMMAND_ACK: this vehicle
// acknowledges every command but never arms.
TEST(LinkSession, ActionsSucceedOnlyWhenTheVehiclesHeartbeatShowsThem) {
  SerialBench bench;
  mav::ControlOptions control;
  control.confirmTimeout = 300;
  bench.session.setControlOptions(control);
  QSignalSpy actions(&bench.session, &LinkSession::actionFinished);
  bench.connect();
  ASSERT_TRUE(waitFor([&] { return bench.session.state() == LinkState::Online; }));
  expectUploadArrivesExact(bench.session, 5, [&] { return bench.vehicle->receiver().mission(); });
  EXPECT_EQ(bench.session.missionState(), mav::MissionState::Ready);
  bench.session.startMission();
  ASSERT_TRUE(waitFor([&] { return actions.count() == 1; }));
  EXPECT_EQ(actions.at(0).at(0).toInt(), static_cast<int>(mav::Action::Start));
  EXPECT_FALSE(actions.at(0).at(1).toBool());
  EXPECT_TRUE(actions.at(0).at(2).toString().contains(
      QStringLiteral("heartbeat shows disarmed in Idle, not armed and driving")))
      << actions.at(0).at(2).toString().toStdString();
  bench.vehicle->setCommandResult(mav::MAV_RESULT_DENIED);
  bench.session.emergencyStop();
  ASSERT_TRUE(waitFor([&] { return actions.count() == 2; }));
  EXPECT_EQ(actions.at(1).at(0).toInt(), static_cast<int>(mav::Action::EmergencyStop));
  EXPECT_FALSE(actions.at(1).at(1).toBool());
  EXPECT_TRUE(actions.at(1).at(2).toString().contains(QStringLiteral("MAV_RESULT_DENIED")));
  // What the vehicle got: start from the first item; disarm with the force magic.
  std::vector<mav::CommandLong> sent;
  for (const mav::Message& m : bench.vehicle->received())
    if (const auto* c = std::get_if<mav::CommandLong>(&m))
      sent.push_back(*c);
  ASSERT_EQ(sent.size(), 2u);
  EXPECT_EQ(sent[0].command, mav::MAV_CMD_MISSION_START);
  EXPECT_EQ(sent[0].param1, 0.0f);
  EXPECT_EQ(sent[1].command, mav::MAV_CMD_COMPONENT_ARM_DISARM);
  EXPECT_EQ(sent[1].param1, 0.0f);
  EXPECT_EQ(sent[1].param2, mav::kForceDisarmMagic);
}

TEST(LinkSession, TurnsTelemetryIntoMapFramePosesAndMissionSignals) {
  SerialBench bench;
  QSignalSpy poses(&bench.session, &LinkSession::poseReceived);
  QSignalSpy current(&bench.session, &LinkSession::missionCurrentChanged);
  QSignalSpy reached(&bench.session, &LinkSession::itemReached);
  QSignalSpy texts(&bench.session, &LinkSession::statusText);
  bench.connect();
  ASSERT_TRUE(waitFor([&] { return bench.session.state() == LinkState::Online; }));

  // Position only: north 2, east 1 is map (1, 2); moving north is heading +y, theta = pi/2.
  mav::LocalPositionNed position;
  position.x = 2;
  position.y = 1;
  position.vx = 0.5;
  bench.vehicle->send(position);
  ASSERT_TRUE(waitFor([&] { return poses.count() == 1; }));
  EXPECT_NEAR(poses.at(0).at(0).toDouble(), 1.0, 1e-6);
  EXPECT_NEAR(poses.at(0).at(1).toDouble(), 2.0, 1e-6);
  EXPECT_NEAR(poses.at(0).at(2).toDouble(), std::numbers::pi / 2, 1e-6);

  // ODOMETRY with yaw 90 degrees (facing east) is map theta 0; a position right after it is not
  // used (ODOMETRY is preferred).
  mav::Odometry odometry;
  odometry.x = -1.5;
  odometry.y = 4.25;
  const double half = std::numbers::pi / 4;
  odometry.q = {static_cast<float>(std::cos(half)), 0, 0, static_cast<float>(std::sin(half))};
  bench.vehicle->send(odometry);
  bench.vehicle->send(position);
  mav::MissionCurrent mc;
  mc.seq = 3;
  mc.total = 9;
  bench.vehicle->send(mc);
  bench.vehicle->send(mc);  // again at 1 Hz: no new signal
  bench.vehicle->send(mav::MissionItemReached{2});
  mav::StatusText text;
  text.severity = mav::MAV_SEVERITY_WARNING;
  text.text = "obstacle ahead";
  bench.vehicle->send(text);
  ASSERT_TRUE(waitFor([&] { return texts.count() == 1; }));
  ASSERT_EQ(poses.count(), 2);
  EXPECT_NEAR(poses.at(1).at(0).toDouble(), 4.25, 1e-6);
  EXPECT_NEAR(poses.at(1).at(1).toDouble(), -1.5, 1e-6);
  EXPECT_NEAR(poses.at(1).at(2).toDouble(), 0.0, 1e-6);
  ASSERT_EQ(current.count(), 1);
  EXPECT_EQ(current.at(0).at(0).toInt(), 3);
  EXPECT_EQ(current.at(0).at(1).toInt(), 9);
  ASSERT_EQ(reached.count(), 1);
  EXPECT_EQ(reached.at(0).at(0).toInt(), 2);
  EXPECT_EQ(texts.at(0).at(0).toInt(), mav::MAV_SEVERITY_WARNING);
  EXPECT_EQ(texts.at(0).at(1).toString(), QStringLiteral("obstacle ahead"));
}

TEST(LinkSession, EmitsStatsAboutFourTimesASecond) {
  SerialBench bench;
  QSignalSpy stats(&bench.session, &LinkSession::statsChanged);
  bench.connect();
  ASSERT_TRUE(waitFor([&] { return stats.count() >= 3; }));
  ASSERT_TRUE(waitFor([&] { return bench.session.stats().frames >= 1; }));
  const LinkStats last = bench.session.stats();
  EXPECT_GT(last.bytesIn, 0);
  EXPECT_GT(last.bytesOut, 0);
  EXPECT_EQ(last.badCrc, 0u);
  EXPECT_GE(last.heartbeatAge, 0.0);
}

TEST(LinkSession, ALostDeviceFailsTheUploadAndTheLinkComesBackWithIt) {
  QTemporaryDir dir;
  const QString device = dir.filePath(QStringLiteral("ttyROBOT"));
  PtyMasterTransport cable;
  ASSERT_TRUE(cable.open());
  ASSERT_TRUE(QFile::link(cable.slavePath(), device));
  TestVehicle vehicle(cable);
  vehicle.setAnswering(false);  // hears the upload, never answers: it stays in progress
  LinkSession session;
  mav::UploadOptions options;
  options.handshakeTimeout = 60000;
  session.setUploadOptions(options);
  QSignalSpy finished(&session, &LinkSession::uploadFinished);
  session.connectLink(serialConfig(device));
  ASSERT_TRUE(waitFor([&] { return session.state() == LinkState::Online; }));
  session.sendMission(missionOf(10));
  ASSERT_TRUE(waitFor([&] { return vehicle.count<mav::MissionCount>() == 1; }));
  EXPECT_TRUE(session.uploadBusy());

  cable.close();  // the cable pulled
  ASSERT_TRUE(QFile::remove(device));
  ASSERT_TRUE(waitFor([&] { return session.state() == LinkState::Lost; }));
  ASSERT_EQ(finished.count(), 1);
  EXPECT_FALSE(finished.at(0).at(0).toBool());
  EXPECT_EQ(finished.at(0).at(1).toString(), QStringLiteral("link lost"));

  ASSERT_TRUE(cable.open());  // plugged back
  ASSERT_TRUE(QFile::link(cable.slavePath(), device));
  vehicle.setAnswering(true);
  ASSERT_TRUE(waitFor([&] { return session.state() == LinkState::Online; }));
  const auto mission = missionOf(10);
  session.sendMission(mission);
  ASSERT_TRUE(waitFor([&] { return finished.count() == 2; }));
  EXPECT_TRUE(finished.at(1).at(0).toBool());
  EXPECT_EQ(vehicle.receiver().mission(), mission);
}

// Two serial ports joined by the fault relay, as over a noisy radio link.
TEST(LinkSession, AMissionArrivesExactOverALossyLine) {
  PtyMasterTransport vehicleEnd, sessionEnd;
  ASSERT_TRUE(vehicleEnd.open());
  ASSERT_TRUE(sessionEnd.open());
  SerialTransport vehiclePort(vehicleEnd.slavePath());
  ASSERT_TRUE(vehiclePort.open());
  test::FaultRelay relay(sessionEnd, vehicleEnd);
  FaultRates rates;
  rates.corruptByte = 0.002;
  rates.dropFrame = 0.05;
  relay.setFaults(test::FaultRelay::AToB, rates, 11);
  relay.setFaults(test::FaultRelay::BToA, rates, 12);
  TestVehicle vehicle(vehiclePort, {.itemTimeout = 100});  // it asks again every 100 ms
  LinkSession session;
  QSignalSpy finished(&session, &LinkSession::uploadFinished);
  session.connectLink(serialConfig(sessionEnd.slavePath()));
  ASSERT_TRUE(waitFor([&] { return session.state() == LinkState::Online; }));
  const auto mission = missionOf(200);
  session.sendMission(mission);
  ASSERT_TRUE(waitFor([&] { return finished.count() == 1; }, 120000));
  EXPECT_TRUE(finished.at(0).at(0).toBool()) << finished.at(0).at(1).toString().toStdString();
  EXPECT_EQ(vehicle.receiver().mission(), mission);
  const auto* counts = relay.faultCounts(test::FaultRelay::AToB);
  EXPECT_GT(counts->framesDropped + counts->bytesCorrupted, 0u);
  EXPECT_GT(session.stats().framesLost + session.stats().badCrc, 0u);
}

TEST(LinkSession, UploadsOverUdpAsTheListeningSide) {
  const LinkConfig config = udpConfig(freeUdpPort());
  LinkSession session;
  session.connectLink(config);
  ASSERT_EQ(session.state(), LinkState::WaitingForVehicle);
  UdpTransport vehicleSocket(UdpTransport::Role::Send, QStringLiteral("127.0.0.1"), config.port);
  ASSERT_TRUE(vehicleSocket.open());
  TestVehicle vehicle(vehicleSocket);
  ASSERT_TRUE(waitFor([&] { return session.state() == LinkState::Online; }));
  expectUploadArrivesExact(session, 25, [&] { return vehicle.receiver().mission(); });
}

// The first vehicle to speak is the one the session talks to; a second one is dropped, and
// the log says so once.
TEST(LinkSession, OverUdpASecondVehicleIsIgnoredAndLoggedOnce) {
  const LinkConfig config = udpConfig(freeUdpPort());
  LinkSession session;
  QSignalSpy log(&session, &LinkSession::logLine);
  session.connectLink(config);
  UdpTransport firstSocket(UdpTransport::Role::Send, QStringLiteral("127.0.0.1"), config.port);
  ASSERT_TRUE(firstSocket.open());
  TestVehicle first(firstSocket);
  ASSERT_TRUE(waitFor([&] { return session.state() == LinkState::Online; }));
  UdpTransport secondSocket(UdpTransport::Role::Send, QStringLiteral("127.0.0.1"), config.port);
  ASSERT_TRUE(secondSocket.open());
  TestVehicle second(secondSocket);
  expectUploadArrivesExact(session, 20, [&] { return first.receiver().mission(); });
  const auto ignored = [&] {
    QStringList lines;
    for (const auto& args : log)
      if (args.at(0).toString().contains(QStringLiteral("ignoring datagrams from")))
        lines << args.at(0).toString();
    return lines;
  };
  ASSERT_TRUE(waitFor([&] { return !ignored().isEmpty(); }));
  waitFor([] { return false; }, 1100);  // a GCS heartbeat and the second's next one
  EXPECT_GT(secondSocket.bytesOut(), 0);
  EXPECT_TRUE(second.received().empty());  // the session answers the first vehicle only
  ASSERT_EQ(ignored().size(), 1);
  EXPECT_EQ(ignored().front(),
            QStringLiteral("udp listen 127.0.0.1:%1: ignoring datagrams from 127.0.0.1:%2 (bound "
                           "to 127.0.0.1:%3)")
                .arg(config.port)
                .arg(secondSocket.localPort())
                .arg(firstSocket.localPort()));
}

// As to ArduPilot SITL's TCP 5760: the session connects, the simulator's vehicle listens.
TEST(LinkSession, UploadsOverTcpToTheSimulatorsVehicleListening) {
  const std::unique_ptr<VehicleLink> vehicle = tcpVehicle(0);
  const quint16 port = static_cast<TcpTransport&>(vehicle->transport()).localPort();
  LinkSession session;
  session.connectLink(tcpConfig(port));
  ASSERT_EQ(session.state(), LinkState::WaitingForVehicle);
  ASSERT_TRUE(waitFor([&] { return session.state() == LinkState::Online; }));
  expectUploadArrivesExact(session, 50, [&] { return vehicle->vehicle().mission(); });
}

TEST(LinkSession, ARefusedTcpConnectionIsDisconnectedWithOneClearReason) {
  const quint16 port = freeTcpPort();
  LinkSession session;
  QSignalSpy states(&session, &LinkSession::stateChanged);
  session.connectLink(tcpConfig(port));
  EXPECT_EQ(session.state(), LinkState::Disconnected);
  ASSERT_EQ(states.count(), 2);  // Connecting, Disconnected
  EXPECT_EQ(states.at(1).at(1).toString(),
            QStringLiteral("tcp 127.0.0.1:%1: connection refused").arg(port));
}

// The simulator stops and starts again on the same port: the session is Lost, then reconnects by
// itself, and the next upload goes through.
TEST(LinkSession, ALostTcpConnectionComesBackWhenTheVehicleListensAgain) {
  const quint16 port = freeTcpPort();
  std::unique_ptr<VehicleLink> vehicle = tcpVehicle(port);
  LinkSession session;
  QSignalSpy states(&session, &LinkSession::stateChanged);
  session.connectLink(tcpConfig(port));
  ASSERT_TRUE(waitFor([&] { return session.state() == LinkState::Online; }));
  vehicle.reset();
  ASSERT_TRUE(waitFor([&] { return session.state() == LinkState::Lost; }));
  EXPECT_EQ(states.last().at(1).toString(),
            QStringLiteral("tcp 127.0.0.1:%1: connection lost (the peer closed the connection)")
                .arg(port));
  vehicle = tcpVehicle(port);
  ASSERT_TRUE(waitFor([&] { return session.state() == LinkState::Online; }));
  ASSERT_GE(states.count(), 2);  // ..., Lost, WaitingForVehicle, Online
  EXPECT_EQ(states.at(states.count() - 2).at(1).toString(),
            QStringLiteral("back on tcp 127.0.0.1:%1").arg(port));
  expectUploadArrivesExact(session, 10, [&] { return vehicle->vehicle().mission(); });
}

TEST(LinkSession, WorksFromAWorkerThreadThroughQueuedCalls) {
  PtyMasterTransport cable;
  ASSERT_TRUE(cable.open());
  TestVehicle vehicle(cable);
  QThread worker;
  auto* session = new LinkSession;
  session->moveToThread(&worker);
  QObject::connect(&worker, &QThread::finished, session, &QObject::deleteLater);
  worker.start();
  // A receiver in this thread: the signals cross threads as queued calls, as in the GUI.
  QObject gui;
  LinkState state = LinkState::Disconnected;
  std::optional<bool> uploaded;
  int statsSeen = 0;
  QObject::connect(session, &LinkSession::stateChanged, &gui,
                   [&](LinkState s, const QString&) { state = s; });
  QObject::connect(session, &LinkSession::uploadFinished, &gui,
                   [&](bool ok, const QString&) { uploaded = ok; });
  QObject::connect(session, &LinkSession::statsChanged, &gui,
                   [&](const LinkStats& stats) { statsSeen += stats.bytesIn > 0 ? 1 : 0; });
  QMetaObject::invokeMethod(session, "connectLink", Qt::QueuedConnection,
                            Q_ARG(bd::LinkConfig, serialConfig(cable.slavePath())));
  ASSERT_TRUE(waitFor([&] { return state == LinkState::Online; }));
  const auto mission = missionOf(30);
  QMetaObject::invokeMethod(session, "sendMission", Qt::QueuedConnection,
                            Q_ARG(std::vector<bd::mav::MissionItemInt>, mission));
  ASSERT_TRUE(waitFor([&] { return uploaded.has_value(); }));
  EXPECT_TRUE(*uploaded);
  EXPECT_EQ(vehicle.receiver().mission(), mission);
  EXPECT_TRUE(waitFor([&] { return statsSeen > 0; }));
  QMetaObject::invokeMethod(session, "disconnectLink", Qt::BlockingQueuedConnection);
  worker.quit();
  worker.wait();
}

}  // namespace
}  // namespace bd
