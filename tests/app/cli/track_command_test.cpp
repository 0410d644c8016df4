// SPDX-License-Identifier: MIT
// `bulldozer track` run as a user runs it: the built binary, files the test writes.
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "planner/registry/planner_registry.h"
#include "tests/support/build_tree_qt.h"
#include "tests/support/cli_runner.h"

namespace {

using namespace bd::test;  // CliRun, runBulldozer, contains, ... (cli_runner.h)

class TrackCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(m_dir.isValid());
    // 100 x 100 free pixels (P5 PGM, white = free) with a block in the middle.
    std::ofstream map(file("map.pgm").toStdString(), std::ios::binary);
    map << "P5\n100 100\n255\n";
    for (int r = 0; r < 100; ++r)
      for (int c = 0; c < 100; ++c)
        map.put(c >= 40 && c < 60 && r >= 40 && r < 60 ? 0 : 255);
    writePath("path.csv", "x,y\n10,20\n80,20\n80,90\n");
  }
  QString file(const QString& name) const { return m_dir.filePath(name); }
  void writePath(const QString& name, const std::string& text) {
    std::ofstream(file(name).toStdString()) << text;
  }
  nlohmann::json readJson(const QString& name) const {
    std::ifstream in(file(name).toStdString());
    return nlohmann::json::parse(in);
  }
  QStringList base() const {
    return {"track", "--map", file("map.pgm"), "--path", file("path.csv")};
  }

  QTemporaryDir m_dir;
};

void expectOneLineError(const CliRun& r) {
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_EQ(lineCount(trimmed(r.err)), 0) << r.err;
  EXPECT_FALSE(trimmed(r.err).empty());
}

TEST(TrackCommandHelp, ListsTheOptions) {
  const CliRun r = runBulldozer({"track", "--help"});
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_TRUE(startsWith(r.out, "Usage: bulldozer track --map FILE")) << r.out;
  for (const char* option : {"--map", "--path", "--profile", "--gains", "--offset", "--report"})
    EXPECT_TRUE(contains(r.out, option)) << option;
}

TEST_F(TrackCommand, WritesReportAndLog) {
  const CliRun r =
      runBulldozer(base() << "--report" << file("track.json") << "--log" << file("log.csv"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "Theta"));
  const auto j = readJson("track.json");
  for (const char* state : {"x", "y", "theta"})
    for (const char* field : {"max_abs", "mae", "rmse", "final"})
      ASSERT_TRUE(j[state][field].is_number()) << state << "." << field;
  EXPECT_EQ(j["profile"], "p3dx");
  EXPECT_EQ(j["gains"], nlohmann::json({2.0, 9.0, 6.0}));
  // No offset, a feasible reference: followed to within a few millimetres.
  EXPECT_LT(j["position"]["max"].get<double>(), 0.05);
  EXPECT_LT(j["position"]["final"].get<double>(), 0.01);
  // 70 + 70 px at 0.05 m/px at up to 0.4 m/s: more than 17.5 s.
  EXPECT_GT(j["completion_time_s"].get<double>(), 70 * 2 * 0.05 / 0.4);
  QFile log(file("log.csv"));
  ASSERT_TRUE(log.open(QIODevice::ReadOnly));
  const QStringList lines = QString::fromUtf8(log.readAll()).trimmed().split('\n');
  EXPECT_TRUE(lines.front().startsWith("t,ref_x,ref_y,ref_theta,x,y,theta"));
  EXPECT_EQ(static_cast<std::size_t>(lines.size() - 1), j["steps"].get<std::size_t>());
}

TEST_F(TrackCommand, OffsetGainsAndSpeedAreUsed) {
  const CliRun r = runBulldozer(base() << "--offset"
                                       << "0,0.2,0"
                                       << "--gains"
                                       << "1,4,4"
                                       << "--speed"
                                       << "0.3"
                                       << "--report" << file("t.json"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = readJson("t.json");
  EXPECT_GT(j["position"]["max"].get<double>(), 0.19);
  EXPECT_LT(j["position"]["final"].get<double>(), 0.01);
  EXPECT_EQ(j["gains"], nlohmann::json({1.0, 4.0, 4.0}));
  EXPECT_DOUBLE_EQ(j["desired_speed"].get<double>(), 0.3);
}

TEST_F(TrackCommand, WorldPathEqualsThePixelPath) {
  // The PGM map: 0.05 m/px, origin (0, 0), 100 px high: world = (0.05 x, 0.05 (100 - y)).
  writePath("world.csv", "x,y\n0.5,4.0\n4.0,4.0\n4.0,0.5\n");
  const CliRun pixels = runBulldozer(base() << "--report" << file("a.json"));
  const CliRun world = runBulldozer({"track", "--map", file("map.pgm"), "--path", file("world.csv"),
                                     "--world", "--report", file("b.json")});
  ASSERT_EQ(pixels.exitCode, 0) << pixels.err;
  ASSERT_EQ(world.exitCode, 0) << world.err;
  const auto a = readJson("a.json"), b = readJson("b.json");
  EXPECT_NEAR(a["reference"]["length_m"].get<double>(), b["reference"]["length_m"].get<double>(),
              1e-9);
  EXPECT_NEAR(a["completion_time_s"].get<double>(), b["completion_time_s"].get<double>(), 1e-9);
}

TEST_F(TrackCommand, BadInputExitsWithOneLine) {
  expectOneLineError(runBulldozer({"track", "--path", file("path.csv")}));  // no --map
  expectOneLineError(runBulldozer(base() << "--profile"
                                         << "hal9000"));
  expectOneLineError(runBulldozer(base() << "--gains"
                                         << "1,2"));
  expectOneLineError(runBulldozer(base() << "--gains"
                                         << "1,0,2"));
  expectOneLineError(runBulldozer(base() << "--speed"
                                         << "5"));
  expectOneLineError(runBulldozer(base() << "--offset"
                                         << "a,b,c"));
  expectOneLineError(
      runBulldozer({"track", "--map", file("map.pgm"), "--path", file("missing.csv")}));
  writePath("outside.csv", "x,y\n10,10\n150,10\n");
  const CliRun outside =
      runBulldozer({"track", "--map", file("map.pgm"), "--path", file("outside.csv")});
  expectOneLineError(outside);
  EXPECT_TRUE(contains(outside.err, "outside.csv")) << outside.err;
  writePath("bad.csv", "x,y\n10,10\n20;20\n");
  const CliRun bad = runBulldozer({"track", "--map", file("map.pgm"), "--path", file("bad.csv")});
  expectOneLineError(bad);
  EXPECT_TRUE(contains(bad.err, "bad.csv:3")) << bad.err;
}

TEST_F(TrackCommand, WithoutAPathItPlansOrSaysPathIsRequired) {
  const CliRun r =
      runBulldozer({"track", "--map", file("map.pgm"), "--start", "10,10", "--goal", "90,90"});
  if (bd::makePlanner("bulldozer")) {
    EXPECT_TRUE(r.exitCode == 0 || r.exitCode == 2) << r.err;
  } else {
    expectOneLineError(r);
    EXPECT_TRUE(contains(r.err, "--path is required")) << r.err;
  }
}

// Issue #11: the tracked robot is the planned one: without --path, track plans for the profile's
// footprint, so on map3 (0.30 m gaps) a P3-DX has no path, and a smaller custom radius has one.
TEST_F(TrackCommand, PlansForTheTrackedRobot) {
  const QString map3 = bd::test::qSourcePath("maps/map3.yaml");
  CliRun r = runBulldozer({"track", "--map", map3});
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "TooNarrow")) << r.err;
  r = runBulldozer({"track", "--map", map3, "--robot-radius", "0.1", "--clearance", "0"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
}

}  // namespace
