// SPDX-License-Identifier: MIT
// `bulldozer send` against the robot simulator (`bulldozer-robot-sim`), run as a user runs both:
// over the simulator's pseudo-terminal, over UDP, over TCP (as to ArduPilot SITL), over a lossy
// relayed serial line; a dead port, a refused connection and bad input.
#include <gtest/gtest.h>
#include <poll.h>

#include <QProcess>
#include <chrono>
#include <cmath>
#include <optional>
#include <span>
#include <sstream>

#include "planner/map/map_io.h"
#include "tests/app/cli/running_sim.h"
#include "tests/support/build_tree_qt.h"
#include "tests/support/cli_runner.h"
#include "tests/support/fault_injector.h"
#include "transport/pty_pair.h"

namespace bd {
namespace {

using namespace bd::test;  // runBulldozer, contains, scratchDir, ... (cli_runner.h)

const QString kMap4 = test::qSourcePath("maps/map4.yaml");

struct MissionRow {
  int seq;
  double x, y;
};

std::vector<MissionRow> readMissionCsv(const std::filesystem::path& file) {
  std::istringstream in(readText(file));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "seq,x,y");
  std::vector<MissionRow> rows;
  while (std::getline(in, line)) {
    MissionRow r{};
    char c1 = 0, c2 = 0;
    std::istringstream fields(line);
    fields >> r.seq >> c1 >> r.x >> c2 >> r.y;
    rows.push_back(r);
  }
  return rows;
}

// Metres in the map frame on the 0.1 mm grid of MISSION_ITEM_INT, so that they survive exactly.
std::vector<Point2> worldPath(int n) {
  std::vector<Point2> path;
  for (int i = 0; i < n; ++i)
    path.push_back({1.0 + 0.0125 * i, 2.5 - 0.0371 * (i % 7)});
  return path;
}

std::string pathCsv(const std::vector<Point2>& path) {
  std::ostringstream out;
  out.precision(17);
  out << "x,y\n";
  for (const Point2& p : path)
    out << p.x << ',' << p.y << '\n';
  return out.str();
}

// firstSeq: the vehicle's number of the first waypoint (ArduPilot's home is seq 0).
void expectMissionIs(const std::filesystem::path& file, const std::vector<Point2>& path,
                     double tolerance, int firstSeq = 0) {
  const std::vector<MissionRow> rows = readMissionCsv(file);
  ASSERT_EQ(rows.size(), path.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].seq, static_cast<int>(i) + firstSeq);
    EXPECT_NEAR(rows[i].x, path[i].x, tolerance) << "waypoint " << i;
    EXPECT_NEAR(rows[i].y, path[i].y, tolerance) << "waypoint " << i;
  }
}

class SendCommand : public ::testing::Test {
 protected:
  void SetUp() override {
#ifndef BULLDOZER_HAS_ROBOT_SIM
    GTEST_SKIP() << "bulldozer-robot-sim is not part of this build";
#endif
    m_dir = scratchDir("send");
  }
  std::filesystem::path file(const std::string& name) const {
    return m_dir / name;
  }
  QString qfile(const std::string& name) const {
    return QString::fromStdString(file(name));
  }
  void writeFile(const std::string& name, const std::string& text) const {
    std::ofstream(file(name)) << text;
  }

  std::filesystem::path m_dir;
};

TEST_F(SendCommand, UploadsOverTheSimulatorsSerialDeviceAndTheMissionIsThePath) {
  const auto path = worldPath(60);
  writeFile("path.csv", pathCsv(path));
  RunningSim sim;
  ASSERT_TRUE(sim.start({"--pty", "--mission-out", qfile("mission.csv")}));
  const CliRun run = runBulldozer({"send", "--port", QString::fromStdString(sim.firstLine()),
                                   "--path", qfile("path.csv"), "--world"});
  ASSERT_EQ(run.exitCode, 0) << run.err << sim.errors();
  EXPECT_TRUE(contains(run.out, "accepted by the vehicle and read back exact: 60 waypoints")) << run.out;
  EXPECT_TRUE(contains(run.err, "60/60 items acknowledged")) << run.err;  // plain lines: no TTY
  EXPECT_FALSE(contains(run.err, "\r"));
  expectMissionIs(file("mission.csv"), path, 1e-9);
}

TEST_F(SendCommand, APixelPathIsConvertedWithTheMap) {
  const LoadedMap map = loadMap(kMap4.toStdString());
  std::vector<Point2> pixels;
  for (int i = 0; i < 12; ++i)
    pixels.push_back({10.5 + 3.25 * i, 20.0 + 1.5 * i});
  writeFile("path.csv", pathCsv(pixels));
  std::vector<Point2> expected;
  for (const Point2& p : pixels)
    expected.push_back(map.grid.toWorld(p));
  RunningSim sim;
  ASSERT_TRUE(sim.start({"--pty", "--mission-out", qfile("mission.csv")}));
  const CliRun run = runBulldozer({"send", "--port", QString::fromStdString(sim.firstLine()),
                                   "--baud", "57600", "--path", qfile("path.csv"), "--map", kMap4});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  expectMissionIs(file("mission.csv"), expected, 0.5e-4);  // the 0.1 mm encoding
}

// As a newcomer runs both: the simulator on a map and nothing said about where the robot stands.
// It used to stand at the map frame's origin, the image's corner, and the start was denied
// "Start denied: robot (0.00, 0.00) off the map"; now it stands on the map's start.
TEST_F(SendCommand, StartsOnAMapWithoutAStartPose) {
  const LoadedMap map = loadMap(kMap4.toStdString());
  ASSERT_TRUE(map.start);
  const Point2 s = *map.start;  // pixels: from the map's start down the map, then right
  writeFile("path.csv",
            pathCsv({s, s + Point2{0.0, 10.0}, s + Point2{0.0, 20.0}, s + Point2{8.0, 20.0}}));
  RunningSim sim;
  ASSERT_TRUE(sim.start({"--pty", "--map", kMap4}));
  const CliRun run = runBulldozer({"send", "--port", QString::fromStdString(sim.firstLine()),
                                   "--path", qfile("path.csv"), "--map", kMap4, "--start"});
  ASSERT_EQ(run.exitCode, 0) << run.err << sim.errors();
  EXPECT_TRUE(contains(run.out, "mission started (the vehicle is armed and driving)")) << run.out;
  EXPECT_FALSE(contains(run.err, "off the map")) << run.err;
}

TEST_F(SendCommand, UploadsAndStartsOverUdp) {
  const auto path = worldPath(25);
  writeFile("path.csv", pathCsv(path));
  const QString endpoint = QStringLiteral("127.0.0.1:%1").arg(freeUdpPort());
  RunningSim sim;
  ASSERT_TRUE(sim.start({"--udp", endpoint, "--mission-out", qfile("mission.csv")}));
  const CliRun run =
      runBulldozer({"send", "--udp", endpoint, "--path", qfile("path.csv"), "--world", "--start"});
  ASSERT_EQ(run.exitCode, 0) << run.err << sim.errors();
  EXPECT_TRUE(contains(run.out, "mission started (the vehicle is armed and driving)")) << run.out;
  expectMissionIs(file("mission.csv"), path, 1e-9);
}

// As against ArduPilot SITL's TCP 5760: the simulator listens, `send` connects.
TEST_F(SendCommand, UploadsOverTcpToTheSimulatorListening) {
  const LoadedMap map = loadMap(kMap4.toStdString());
  std::vector<Point2> pixels, expected;
  for (int i = 0; i < 30; ++i)
    pixels.push_back({12.5 + 2.0 * i, 30.25 + 0.5 * (i % 5)});
  for (const Point2& p : pixels)
    expected.push_back(map.grid.toWorld(p));
  writeFile("path.csv", pathCsv(pixels));
  const quint16 port = freeTcpPort();
  RunningSim sim;
  ASSERT_TRUE(sim.start({"--tcp-listen", QString::number(port), "--map", kMap4, "--mission-out",
                         qfile("mission.csv")}));
  EXPECT_EQ(sim.firstLine(), "tcp listen 127.0.0.1:" + std::to_string(port));
  const CliRun run = runBulldozer({"send", "--tcp", QStringLiteral("127.0.0.1:%1").arg(port),
                                   "--map", kMap4, "--path", qfile("path.csv")});
  ASSERT_EQ(run.exitCode, 0) << run.err << sim.errors();
  EXPECT_TRUE(contains(run.out, "accepted by the vehicle and read back exact: 30 waypoints")) << run.out;
  expectMissionIs(file("mission.csv"), expected, 0.5e-4);  // the 0.1 mm encoding
}

// The "done when": a geo-referenced map (map4 carries its datum), `bulldozer send --tcp
// ... --start` against the simulator as ArduPilot (or PX4) listening on TCP like SITL: the
// mission is accepted in global waypoints and read back exact, the vehicle arms and drives it,
// and what it holds is the path (through the datum, to the degE7 step).
TEST_F(SendCommand, StartsAnArduPilotOrPx4RoverOverTcpWithGlobalWaypoints) {
  const LoadedMap map = loadMap(kMap4.toStdString());
  ASSERT_TRUE(map.grid.datum().has_value());
  std::vector<Point2> pixels, expected;
  for (int i = 0; i < 12; ++i)
    pixels.push_back({45.5 + 1.5 * (i % 4), 8.5 + 1.0 * i});
  for (const Point2& p : pixels)
    expected.push_back(map.grid.toWorld(p));
  writeFile("path.csv", pathCsv(pixels));
  for (const char* autopilot : {"ardupilot", "px4"}) {
    SCOPED_TRACE(autopilot);
    const quint16 port = freeTcpPort();
    RunningSim sim;
    ASSERT_TRUE(sim.start({"--autopilot", autopilot, "--tcp-listen", QString::number(port),
                           "--map", kMap4, "--mission-out", qfile("mission.csv")}));
    const CliRun run =
        runBulldozer({"send", "--tcp", QStringLiteral("127.0.0.1:%1").arg(port), "--map", kMap4,
                      "--path", qfile("path.csv"), "--start"});
    ASSERT_EQ(run.exitCode, 0) << run.err << sim.errors();
    EXPECT_TRUE(contains(run.out, "accepted by the vehicle and read back exact: 12 waypoints"))
        << run.out;
    const std::string mode = std::string(autopilot) == "px4" ? "AUTO MISSION" : "AUTO";
    EXPECT_TRUE(contains(run.out, "mission started (the vehicle is armed in " + mode + ")"))
        << run.out;
    // degE7: about 1.1 cm; ArduPilot's waypoints from seq 1 (home is 0).
    expectMissionIs(file("mission.csv"), expected, 0.012,
                    std::string(autopilot) == "ardupilot" ? 1 : 0);
  }
}

TEST_F(SendCommand, AGlobalVehicleWithoutADatumIsBadInput) {
  const QString map3 = test::qSourcePath("maps/map3.yaml");  // no datum
  writeFile("path.csv", pathCsv({{10.5, 10.5}, {20.5, 10.5}}));
  const quint16 port = freeTcpPort();
  RunningSim sim;
  ASSERT_TRUE(sim.start({"--autopilot", "ardupilot", "--datum", "47.4,8.5", "--tcp-listen",
                         QString::number(port)}));
  const CliRun run = runBulldozer({"send", "--tcp", QStringLiteral("127.0.0.1:%1").arg(port),
                                   "--map", map3, "--path", qfile("path.csv")});
  EXPECT_EQ(run.exitCode, 1) << run.err;
  EXPECT_EQ(run.err,
            "bulldozer send: the vehicle is ArduPilot, which takes latitude / longitude waypoints "
            "only: give the map a datum or --datum LAT,LON[,HEADING]\n");
}

TEST_F(SendCommand, ARefusedTcpConnectionIsOneLine) {
  writeFile("path.csv", pathCsv(worldPath(5)));
  const QString endpoint = QStringLiteral("127.0.0.1:%1").arg(freeTcpPort());  // nobody there
  const CliRun run =
      runBulldozer({"send", "--tcp", endpoint, "--path", qfile("path.csv"), "--world"});
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_EQ(run.err,
            "bulldozer send: cannot open tcp " + endpoint.toStdString() + ": connection refused\n");
}

TEST_F(SendCommand, TheSimulatorTakesExactlyOneLink) {
#ifdef BULLDOZER_HAS_ROBOT_SIM
  for (const QStringList& arguments : {QStringList{"--pty", "--tcp-listen", "5760"},
                                       QStringList{"--tcp-listen", "0.0.0.0"}, QStringList{}}) {
    const CliRun run = runProgram(test::qPath(test::robotSimProgram()), arguments, {}, 30000);
    EXPECT_EQ(run.exitCode, 1) << arguments.join(' ').toStdString() << "\n" << run.err;
    EXPECT_EQ(lineCount(run.err), 1) << run.err;
    EXPECT_TRUE(contains(run.err, arguments.size() == 2 ? "--tcp-listen: '0.0.0.0' is not PORT"
                                                        : "give exactly one of --port DEVICE, "
                                                          "--udp HOST:PORT, --pty or --tcp-listen"))
        << run.err;
  }
#endif
}

// Nobody at the other end of the line: the handshake's retries run out.
TEST_F(SendCommand, ADeadPortFailsWithTheTimeoutLine) {
  writeFile("path.csv", pathCsv(worldPath(5)));
  PtyPair dead;
  ASSERT_TRUE(dead.open());
  const CliRun run =
      runBulldozer({"send", "--port", dead.slavePath(), "--path", qfile("path.csv"), "--world",
                    "--wait-vehicle", "0", "--handshake-timeout", "100", "--retries", "2"});
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_TRUE(contains(run.err,
                       "bulldozer send: upload failed: timeout: the vehicle did not answer "
                       "MISSION_COUNT (3 attempts)"))
      << run.err;
  const CliRun waiting = runBulldozer({"send", "--port", dead.slavePath(), "--path",
                                       qfile("path.csv"), "--world", "--wait-vehicle", "0.5"});
  EXPECT_EQ(waiting.exitCode, 2);
  EXPECT_TRUE(contains(waiting.err, "no vehicle heartbeat within 0.5 s")) << waiting.err;
  EXPECT_EQ(lineCount(waiting.err), 1) << waiting.err;
}

// One direction of the relay below: what one master read, through the faults, into the other.
void relayOnce(PtyPair& from, PtyPair& to, FaultInjector& faults, Millis now) {
  const QByteArray in = from.readMaster();
  const auto* data = reinterpret_cast<const std::uint8_t*>(in.constData());
  std::vector<std::uint8_t> out = faults.process(std::span(data, in.size()), now);
  const std::vector<std::uint8_t> due = faults.release(now);
  out.insert(out.end(), due.begin(), due.end());
  if (!out.empty())
    to.writeMaster(
        QByteArray(reinterpret_cast<const char*>(out.data()), static_cast<qsizetype>(out.size())));
}

// The two programs on two pseudo-terminals whose masters this test joins through seeded faults
// (no event loop here: poll() on the masters while the upload runs).
TEST_F(SendCommand, AMissionArrivesExactOverALossySerialLine) {
  const auto path = worldPath(150);
  writeFile("path.csv", pathCsv(path));
  PtyPair simLine, sendLine;
  ASSERT_TRUE(simLine.open());
  ASSERT_TRUE(sendLine.open());
  RunningSim sim;
  ASSERT_TRUE(sim.start({"--port", simLine.slavePath(), "--mission-out", qfile("mission.csv")}));
  FaultRates rates;
  rates.corruptByte = 0.002;
  rates.dropFrame = 0.03;
  FaultInjector toSim(rates, 5), toSend(rates, 6);
  QProcess send;
  send.start(test::qPath(test::cliProgram()),
             {"send", "--port", sendLine.slavePath(), "--path", qfile("path.csv"), "--world"});
  ASSERT_TRUE(send.waitForStarted(10000));
  std::chrono::steady_clock::time_point begin = std::chrono::steady_clock::now();
  const auto elapsed = [&] {
    return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() -
                                                                 begin)
        .count();
  };
  while (send.state() != QProcess::NotRunning && elapsed() < 120000) {
    pollfd fds[2] = {{simLine.masterFd(), POLLIN, 0}, {sendLine.masterFd(), POLLIN, 0}};
    if (::poll(fds, 2, 1) == 0)
      send.waitForFinished(1);  // lets QProcess notice the exit
    relayOnce(sendLine, simLine, toSim, elapsed());
    relayOnce(simLine, sendLine, toSend, elapsed());
  }
  ASSERT_EQ(send.state(), QProcess::NotRunning) << "no result within 120 s";
  const std::string err = send.readAllStandardError().toStdString();
  ASSERT_EQ(send.exitCode(), 0) << err;
  EXPECT_GT(toSim.counts().framesDropped + toSim.counts().bytesCorrupted +
                toSend.counts().framesDropped + toSend.counts().bytesCorrupted,
            0u);
  expectMissionIs(file("mission.csv"), path, 1e-9);
}

TEST_F(SendCommand, BadInputExitsOneWithOneLineNamingTheProblem) {
  writeFile("path.csv", pathCsv(worldPath(3)));
  writeFile("broken.csv", "x,y\n1,abc\n");
  writeFile("far.csv", "x,y\n1,1\n-1000,-1000\n");
  PtyPair port;
  ASSERT_TRUE(port.open());
  const QString device = port.slavePath();
  const QString csv = qfile("path.csv");
  const std::vector<std::pair<QStringList, std::string>> cases = {
      {{"send", "--path", csv, "--world"}, "give exactly one of --port"},
      {{"send", "--port", device, "--udp", "127.0.0.1:14550", "--path", csv}, "exactly one"},
      {{"send", "--port", device}, "--path is required"},
      {{"send", "--port", device, "--path", csv}, "give --map to convert it"},
      {{"send", "--port", qfile("nothing"), "--path", csv, "--world"}, "does not exist"},
      {{"send", "--port", device, "--baud", "fast", "--path", csv, "--world"}, "--baud"},
      {{"send", "--udp", "localhost", "--path", csv, "--world"}, "is not HOST:PORT"},
      {{"send", "--udp", "127.0.0.1:14550", "--tcp", "127.0.0.1:5760", "--path", csv, "--world"},
       "give exactly one of --port DEVICE, --udp HOST:PORT and --tcp HOST:PORT"},
      {{"send", "--tcp", "localhost", "--path", csv, "--world"},
       "--tcp: 'localhost' is not HOST:PORT"},
      {{"send", "--port", device, "--path", qfile("broken.csv"), "--world"}, "broken.csv"},
      {{"send", "--port", device, "--path", qfile("missing.csv"), "--world"}, "missing.csv"},
      {{"send", "--port", device, "--path", csv, "--world", "--retries", "-1"}, "--retries"},
      {{"send", "--port", device, "--path", qfile("far.csv"), "--map", kMap4, "--world"},
       "waypoint 2 (-1000"},
  };
  for (const auto& [arguments, message] : cases) {
    const CliRun run = runBulldozer(arguments);
    EXPECT_EQ(run.exitCode, 1) << arguments.join(' ').toStdString() << "\n" << run.err;
    EXPECT_TRUE(contains(run.err, message)) << arguments.join(' ').toStdString() << "\n" << run.err;
    EXPECT_EQ(lineCount(run.err), 1) << run.err;
  }
}

TEST_F(SendCommand, HelpListsTheOptions) {
  const CliRun run = runBulldozer({"send", "--help"});
  ASSERT_EQ(run.exitCode, 0);
  for (const char* option :
       {"--port", "--baud", "--udp", "--tcp", "--path", "--map", "--world", "--start",
        "--handshake-timeout", "--item-timeout", "--retries", "--wait-vehicle"})
    EXPECT_TRUE(contains(run.out, option)) << option;
}

}  // namespace
}  // namespace bd
