// SPDX-License-Identifier: MIT
// MAVLink 2 signing on the command line (issue #23): `bulldozer key new`, and `bulldozer send
// --signing-key` against `bulldozer-robot-sim --signing-key`, with the same key and with another.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <QtGlobal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/app/cli/running_sim.h"
#include "tests/support/build_tree_qt.h"
#include "tests/support/cli_runner.h"

namespace bd {
namespace {

using namespace bd::test;

class Signing : public ::testing::Test {
 protected:
  void SetUp() override {
    m_dir = scratchDir("signing");
    // The signing clocks' state files go here, not into the user's ~/.local/state (the children
    // inherit it).
    qputenv("XDG_STATE_HOME", QByteArray::fromStdString((m_dir / "state").string()));
  }
  void TearDown() override { qunsetenv("XDG_STATE_HOME"); }
  QString qfile(const std::string& name) const { return QString::fromStdString(m_dir / name); }
  // A key made by the command under test.
  QString newKey(const std::string& name) const {
    const CliRun run = runBulldozer({"key", "new", qfile(name)});
    EXPECT_EQ(run.exitCode, 0) << run.err;
    return qfile(name);
  }
  void writePath() const {
    std::ofstream(m_dir / "path.csv") << "x,y\n1,2.5\n1.5,2.5\n2,3\n";
  }

  std::filesystem::path m_dir;
};

int lineCount(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

TEST_F(Signing, KeyNewWritesAnOwnerOnlyFileAndSaysNothingSecret) {
  const CliRun run = runBulldozer({"key", "new", qfile("robot.key")});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_EQ(run.out, "wrote a new signing key to " + qfile("robot.key").toStdString() +
                         " (mode 0600)\n");
  EXPECT_TRUE(run.err.empty()) << run.err;
  struct stat st {};
  ASSERT_EQ(::stat((m_dir / "robot.key").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  std::string key = readText(m_dir / "robot.key");
  ASSERT_EQ(key.size(), 65u);
  key.pop_back();
  EXPECT_FALSE(contains(run.out, key));  // the key is not printed
}

TEST_F(Signing, KeyNewTwiceOnOneFileRefusesTheSecondAndKeepsTheKey) {
  const QString key = newKey("robot.key");
  const std::string before = readText(m_dir / "robot.key");
  const CliRun again = runBulldozer({"key", "new", key});
  EXPECT_EQ(again.exitCode, 1);
  EXPECT_EQ(lineCount(again.err), 1) << again.err;
  EXPECT_TRUE(contains(again.err, "a file is already there")) << again.err;
  EXPECT_TRUE(again.out.empty());
  EXPECT_EQ(readText(m_dir / "robot.key"), before);
}

TEST_F(Signing, AKeyFileOthersCanReadIsRefusedInOneLine) {
  const QString key = newKey("robot.key");
  ASSERT_EQ(::chmod(key.toLocal8Bit().constData(), 0644), 0);
  writePath();
  const CliRun send = runBulldozer({"send", "--udp", "127.0.0.1:1", "--path", qfile("path.csv"),
                                    "--world", "--signing-key", key});
  EXPECT_EQ(send.exitCode, 1);
  EXPECT_EQ(send.err, "bulldozer send: " + key.toStdString() +
                          ": the signing key is readable by others (mode 0644): chmod 600 " +
                          key.toStdString() + "\n");
  const CliRun sim = runProgram(test::qPath(test::robotSimProgram()),
                                {"--udp", "127.0.0.1:1", "--signing-key", key}, {}, 10000);
  EXPECT_EQ(sim.exitCode, 1);
  EXPECT_EQ(lineCount(sim.err), 1) << sim.err;
  EXPECT_TRUE(contains(sim.err, "readable by others (mode 0644)")) << sim.err;
}

// The owner's station and robot share a key: the mission goes up and starts, over UDP (the
// listener binds to the signed vehicle) and TCP.
TEST_F(Signing, SendWithTheRobotsKeyUploadsAndStarts) {
  const QString key = newKey("robot.key");
  writePath();
  const QString endpoint = QStringLiteral("127.0.0.1:%1").arg(freeUdpPort());
  RunningSim sim;
  ASSERT_TRUE(sim.start({"--udp", endpoint, "--signing-key", key}));
  const CliRun run = runBulldozer({"send", "--udp", endpoint, "--path", qfile("path.csv"),
                                   "--world", "--start", "--signing-key", key});
  ASSERT_EQ(run.exitCode, 0) << run.err << sim.errors();
  EXPECT_TRUE(contains(run.out, "mission started (the vehicle is armed and driving)")) << run.out;
  EXPECT_FALSE(contains(run.out + run.err, readText(m_dir / "robot.key").substr(0, 64)));
  // The clocks' state, one file per program, in the XDG state directory.
  EXPECT_TRUE(std::filesystem::exists(m_dir / "state/bulldozer/bulldozer-send.signing-clock"));
  EXPECT_TRUE(
      std::filesystem::exists(m_dir / "state/bulldozer/bulldozer-robot-sim.signing-clock"));
}

TEST_F(Signing, SendWithAnotherKeyFailsInOneLineNamingTheKey) {
  const QString robotKey = newKey("robot.key");
  const QString otherKey = newKey("other.key");
  writePath();
  const quint16 port = freeTcpPort();
  RunningSim sim;
  ASSERT_TRUE(sim.start({"--tcp-listen", QString::number(port), "--signing-key", robotKey}));
  const QString endpoint = QStringLiteral("127.0.0.1:%1").arg(port);
  const CliRun run =
      runBulldozer({"send", "--tcp", endpoint, "--path", qfile("path.csv"), "--world", "--start",
                    "--wait-vehicle", "2", "--signing-key", otherKey});
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_EQ(lineCount(run.err), 1) << run.err;
  EXPECT_TRUE(startsWith(run.err, "bulldozer send: no vehicle heartbeat accepted within 2 s on tcp " +
                                      endpoint.toStdString() + " ("))
      << run.err;
  EXPECT_TRUE(contains(run.err, "the vehicle may use another signing key)")) << run.err;
  // And with no key at all: the vehicle's signed frames are dropped, and the line says so.
  const CliRun unsigned_ = runBulldozer({"send", "--tcp", endpoint, "--path", qfile("path.csv"),
                                         "--world", "--wait-vehicle", "2"});
  EXPECT_EQ(unsigned_.exitCode, 2);
  EXPECT_TRUE(contains(unsigned_.err, "the vehicle signs; give --signing-key")) << unsigned_.err;
}

// SETUP_SIGNING: a robot that does not sign yet takes the owner's key over the (trusted) link,
// proves it with a heartbeat signed with it, and from then on hears only that key.
TEST_F(Signing, KeyProvisionGivesTheRobotTheKeyAndThenOnlyItWorks) {
  const QString key = newKey("robot.key");
  writePath();
  const quint16 port = freeTcpPort();
  RunningSim sim;
  ASSERT_TRUE(sim.start({"--tcp-listen", QString::number(port)}));  // unsigned
  const QString endpoint = QStringLiteral("127.0.0.1:%1").arg(port);
  // Without --yes nothing is sent: the key would cross the link in clear text.
  const CliRun unconfirmed =
      runBulldozer({"key", "provision", "--tcp", endpoint, "--signing-key", key});
  EXPECT_EQ(unconfirmed.exitCode, 1);
  EXPECT_EQ(lineCount(unconfirmed.err), 1) << unconfirmed.err;
  EXPECT_TRUE(contains(unconfirmed.err, "confirm with --yes")) << unconfirmed.err;
  const CliRun provision =
      runBulldozer({"key", "provision", "--tcp", endpoint, "--signing-key", key, "--yes"});
  ASSERT_EQ(provision.exitCode, 0) << provision.err << sim.errors();
  EXPECT_EQ(provision.out,
            "the vehicle signs with the new key: use --signing-key with it from now on\n");
  // Unsigned, the station no longer hears the robot; with the key it uploads.
  const CliRun unsigned_ = runBulldozer({"send", "--tcp", endpoint, "--path", qfile("path.csv"),
                                         "--world", "--wait-vehicle", "2"});
  EXPECT_EQ(unsigned_.exitCode, 2);
  EXPECT_TRUE(contains(unsigned_.err, "the vehicle signs; give --signing-key")) << unsigned_.err;
  const CliRun signed_ = runBulldozer({"send", "--tcp", endpoint, "--path", qfile("path.csv"),
                                       "--world", "--signing-key", key});
  EXPECT_EQ(signed_.exitCode, 0) << signed_.err;
}

}  // namespace
}  // namespace bd
