// SPDX-License-Identifier: MIT
// Benchmark, not a test: a mission upload through LinkSession over two pseudo-terminal serial
// ports joined by the pacing FaultRelay, against the simulator's vehicle (VehicleLink, telemetry
// on) or a bare MissionReceiver (telemetry off). Prints the time, the bytes both ways and the
// line-rate bound (bytes x 10 / baud). Usage:
//   transport_upload_benchmark [--items N] [--baud B] [--vehicle sim|receiver] [--corrupt P]
//                              [--drop-frame P] [--seed S] [--runs R]
#include <QCommandLineParser>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <cstdio>
#include <optional>

#include "planner/link/mission_items.h"
#include "planner/link/mission_uploader.h"
#include "tests/support/transport/fault_relay.h"
#include "tests/support/transport/test_vehicle.h"
#include "tests/support/transport/transport_test_support.h"
#include "transport/link_session.h"
#include "transport/pty_master_transport.h"
#include "transport/serial_transport.h"
#include "transport/vehicle_link.h"
#include "planner/link/autopilot.h"
#include "planner/link/mission_control.h"

namespace bd {
namespace {

struct Setup {
  int items = 1000;
  int baud = 115200;
  bool simVehicle = true;
  mav::Autopilot autopilot = mav::Autopilot::Generic;  // the simulator's (sim only)
  bool readBack = true;  // the station reads the mission back and compares (its default)
  FaultRates rates;
  std::uint64_t seed = 1;
};

struct Measured {
  bool ok = false;
  QString message;
  double ms = 0;
  qint64 bytesToVehicle = 0, bytesToStation = 0;
  int itemsSent = 0;
};

const GeoDatum kDatum{47.397742, 8.545594, 0.0};

std::vector<Point2> pathOf(int n) {
  std::vector<Point2> path;
  for (int i = 0; i < n; ++i)
    path.push_back({0.05 * i, 0.02 * (i % 50)});
  return path;
}

Measured runOnce(const Setup& s) {
  PtyMasterTransport vehicleEnd, stationEnd;
  vehicleEnd.open();
  stationEnd.open();
  test::FaultRelay relay(stationEnd, vehicleEnd);
  relay.setBaud(s.baud);
  relay.setFaults(test::FaultRelay::AToB, s.rates, s.seed);
  relay.setFaults(test::FaultRelay::BToA, s.rates, s.seed + 1);
  std::optional<VehicleLink> sim;
  std::optional<SerialTransport> receiverPort;
  std::optional<test::TestVehicle> receiver;
  if (s.simVehicle) {
    mav::VehicleOptions options;
    options.autopilot = s.autopilot;
    options.datum = kDatum;
    sim.emplace(options, std::make_unique<SerialTransport>(vehicleEnd.slavePath(), s.baud));
    sim->start();
  } else {
    receiverPort.emplace(vehicleEnd.slavePath(), s.baud);
    receiverPort->open();
    receiver.emplace(*receiverPort);
  }
  LinkSession session;
  mav::ControlOptions control;
  control.readBack = s.readBack;
  session.setControlOptions(control);
  LinkConfig config;
  config.device = stationEnd.slavePath();
  config.baud = s.baud;
  Measured m;
  std::optional<bool> finished;
  QObject::connect(&session, &LinkSession::uploadFinished, [&](bool ok, const QString& message) {
    finished = ok;
    m.message = message;
  });
  QObject::connect(&session, &LinkSession::logLine, [&](const QString& line) {
    m.itemsSent += line.startsWith(QStringLiteral("-> MISSION_ITEM_INT")) ? 1 : 0;  // upload only
  });
  session.connectLink(config);
  test::waitFor([&] { return session.state() == LinkState::Online; }, 10000);
  const qint64 toVehicle0 = relay.delivered(test::FaultRelay::AToB);
  const qint64 toStation0 = relay.delivered(test::FaultRelay::BToA);
  QElapsedTimer clock;
  clock.start();
  session.sendPath(PathUpload{pathOf(s.items), kDatum, std::nullopt, 0.0f});
  test::waitFor([&] { return finished.has_value(); }, 3600 * 1000);
  m.ms = clock.nsecsElapsed() / 1e6;
  m.ok = finished.value_or(false);
  m.bytesToVehicle = relay.delivered(test::FaultRelay::AToB) - toVehicle0;
  m.bytesToStation = relay.delivered(test::FaultRelay::BToA) - toStation0;
  return m;
}

}  // namespace
}  // namespace bd

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  QCommandLineParser p;
  p.addOptions({{"items", "Waypoints.", "N", "1000"},
                {"baud", "Line rate.", "B", "115200"},
                {"vehicle", "sim (VehicleLink, telemetry on) or receiver.", "KIND", "sim"},
                {"corrupt", "Corrupted byte rate per direction.", "P", "0"},
                {"drop-frame", "Dropped frame rate per direction.", "P", "0"},
                {"seed", "Seed of the faults.", "S", "1"},
                {"autopilot", "The simulator as ardupilot, px4 or generic.", "NAME", "generic"},
                {"read-back", "1: read the mission back and compare (the default), 0: not.", "0|1",
                 "1"},
                {"runs", "Repetitions.", "R", "3"}});
  p.process(app);
  bd::Setup s;
  s.items = p.value("items").toInt();
  s.baud = p.value("baud").toInt();
  s.simVehicle = p.value("vehicle") == QStringLiteral("sim");
  s.rates.corruptByte = p.value("corrupt").toDouble();
  s.rates.dropFrame = p.value("drop-frame").toDouble();
  s.seed = p.value("seed").toULongLong();
  s.autopilot = bd::mav::parseAutopilot(p.value("autopilot").toStdString()).value_or(s.autopilot);
  s.readBack = p.value("read-back") != QStringLiteral("0");
  std::printf(
      "items baud vehicle   corrupt drop  ok  ms       to_vehicle to_station bound_ms ratio"
      "  items_sent\n");
  for (int run = 0; run < p.value("runs").toInt(); ++run) {
    const bd::Measured m = bd::runOnce(s);
    const double bound = (m.bytesToVehicle + m.bytesToStation) * 10.0 * 1000.0 / s.baud;
    std::printf("%5d %6d %-10s %.3f %.3f %d %8.0f %10lld %10lld %8.0f %5.3f %d  %s\n", s.items,
                s.baud, s.simVehicle ? bd::mav::autopilotName(s.autopilot) : "receiver", s.rates.corruptByte, s.rates.dropFrame,
                m.ok ? 1 : 0, m.ms, static_cast<long long>(m.bytesToVehicle),
                static_cast<long long>(m.bytesToStation), bound, m.ms / bound, m.itemsSent,
                qPrintable(m.message));
    s.seed += 2;
  }
  return 0;
}
