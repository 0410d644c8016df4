// SPDX-License-Identifier: MIT
// `bulldozer-studio --screenshot out.png --dock robot --connect udp:...` as the README runs it: a
// real simulator in the background, the application connects, sends its planned path, starts the
// mission and grabs the window. The simulator's mission file shows the path arrived; the picture is
// a real window (not blank) with the robot drawn on it.
#include <gtest/gtest.h>

#include <QImage>
#include <QProcessEnvironment>
#include <QTemporaryDir>
#include <set>

#include "tests/app/cli/running_sim.h"
#include "tests/support/build_tree_qt.h"
#include "tests/support/cli_runner.h"

namespace bd {
namespace {

using namespace bd::test;

// Rows of the simulator's --mission-out file (header seq,x,y).
int missionRows(const std::string& text) {
  return lineCount(text) - 1;
}

TEST(StudioRobotScreenshot, ConnectsToTheSimulatorSendsThePathAndGrabsTheRobotPanel) {
#if !defined(BULLDOZER_HAS_ROBOT_SIM) || !defined(BULLDOZER_HAS_STUDIO)
  GTEST_SKIP() << "bulldozer-robot-sim or bulldozer-studio is not part of this build";
#else
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString mission = dir.filePath("mission.csv"), png = dir.filePath("robot.png");
  const QString endpoint = QStringLiteral("127.0.0.1:%1").arg(freeUdpPort());
  const QString map = test::qSourcePath("maps/map4.yaml");
  RunningSim sim;
  ASSERT_TRUE(sim.start({"--udp", endpoint, "--map", map, "--speed-factor", "2", "--mission-out",
                         mission}));

  QProcess studio;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.insert("QT_QPA_PLATFORM", "offscreen");
  env.insert("XDG_CONFIG_HOME", dir.filePath("config"));  // never the user's settings
  env.insert("XDG_DATA_HOME", dir.filePath("data"));
  studio.setProcessEnvironment(env);
  studio.start(test::qPath(test::studioProgram()),
               {"--screenshot", png, "--dock", "robot", "--connect", "udp:" + endpoint, map});
  ASSERT_TRUE(studio.waitForFinished(120000)) << "the application did not finish within 120 s";
  const std::string err = studio.readAllStandardError().toStdString();
  ASSERT_EQ(studio.exitStatus(), QProcess::NormalExit) << err;
  ASSERT_EQ(studio.exitCode(), 0) << err << sim.errors();

  // The path the window planned arrived whole at the simulator.
  EXPECT_GE(missionRows(readText(mission.toStdString())), 2);
  // A window, not an empty image: many colours, and the robot marker's orange among them.
  const QImage image(png);
  ASSERT_FALSE(image.isNull());
  EXPECT_GE(image.width(), 800);
  std::set<QRgb> colours;
  int orange = 0;
  for (int y = 0; y < image.height(); y += 2)
    for (int x = 0; x < image.width(); x += 2) {
      const QColor c = image.pixelColor(x, y);
      colours.insert(c.rgb());
      orange += c.red() > 200 && c.green() > 110 && c.green() < 190 && c.blue() < 100;
    }
  EXPECT_GT(colours.size(), 50u);
  EXPECT_GT(orange, 20) << "no robot marker on the canvas";
#endif
}

}  // namespace
}  // namespace bd
