// SPDX-License-Identifier: MIT
// `bulldozer plan`, run as a user runs it: the built binary, its exit code, files and messages.
#include <gtest/gtest.h>

#include <QProcess>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "planner/core/geo_datum.h"
#include "planner/link/plan_files.h"
#include "planner/map/inflation.h"
#include "planner/map/map_io.h"
#include "planner/paths/line_of_sight.h"
#include "tests/support/build_tree_qt.h"
#include "tests/support/cli_runner.h"

namespace bd {
namespace {

using namespace bd::test;  // CliRun, runBulldozer, contains, ... (cli_runner.h)

const QString kMap4 = test::qSourcePath("maps/map4.yaml");

Path readCsv(const std::string& text) {
  Path path;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "x,y");
  while (std::getline(in, line)) {
    const auto comma = line.find(',');
    path.push_back({std::stod(line.substr(0, comma)), std::stod(line.substr(comma + 1))});
  }
  return path;
}

class PlanCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    m_dir = std::filesystem::temp_directory_path() /
            ("bd_plan_test_" +
             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(m_dir);
    std::filesystem::create_directories(m_dir);
  }
  void TearDown() override { std::filesystem::remove_all(m_dir); }
  QString file(const char* name) const { return QString::fromStdString((m_dir / name).string()); }
  std::filesystem::path m_dir;
};

TEST_F(PlanCommand, PlansOnMap4WithTheMapsDefaultStartAndGoal) {
  const CliRun r = runBulldozer(
      {"plan", "--map", kMap4, "--out", file("path.csv"), "--report", file("report.json")});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const LoadedMap map = loadMap(kMap4.toStdString());
  const Path path = readCsv(readText(m_dir / "path.csv"));
  ASSERT_GE(path.size(), 2u);
  EXPECT_NEAR(path.front().x, map.start->x, 1e-6);
  EXPECT_NEAR(path.front().y, map.start->y, 1e-6);
  EXPECT_NEAR(path.back().x, map.goal->x, 1e-6);
  EXPECT_NEAR(path.back().y, map.goal->y, 1e-6);
  // map4's U stands between start and goal: the straight line is blocked, the path is not.
  EXPECT_FALSE(segmentFree(map.grid, *map.start, *map.goal));
  for (std::size_t i = 1; i < path.size(); ++i) {
    const int n = 2000;
    for (int k = 0; k <= n; ++k)
      EXPECT_TRUE(map.grid.isFree(path[i - 1] + (path[i] - path[i - 1]) * (double(k) / n)));
  }
  const auto report = nlohmann::json::parse(readText(m_dir / "report.json"));
  EXPECT_EQ(report["status"], "Success");
  EXPECT_EQ(report["planner"], "bulldozer");
  EXPECT_NEAR(report["length_px"].get<double>(), pathLength(path), 1e-3);
  EXPECT_NEAR(report["length_m"].get<double>(), pathLength(path) * map.grid.resolution(), 1e-4);
  for (const char* phase :
       {"total", "field", "blocks", "fill", "descent", "corridor", "optimisation", "detours",
        "shortcuts", "taut"})
    EXPECT_TRUE(report["time_ms"].contains(phase)) << phase;
  EXPECT_GT(report["fill_iterations"].get<double>(), 0);  // map4's U is a trap
  EXPECT_EQ(report["parameters"]["block"], "10");
  EXPECT_EQ(report["start"]["x"].get<double>(), map.start->x);
  EXPECT_TRUE(report["metrics"].contains("min_clearance_px"));
  EXPECT_TRUE(report["metrics"].contains("turns"));
}

TEST_F(PlanCommand, SameInputsSameSeedGiveAByteIdenticalCsv) {
  const QStringList common = {"plan", "--map", kMap4, "--seed", "42", "--optimizer", "gwo"};
  ASSERT_EQ(runBulldozer(common + QStringList{"--out", file("a.csv")}).exitCode, 0);
  ASSERT_EQ(runBulldozer(common + QStringList{"--out", file("b.csv")}).exitCode, 0);
  const std::string a = readText(m_dir / "a.csv"), b = readText(m_dir / "b.csv");
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, b);
}

TEST_F(PlanCommand, WorldCoordinatesInAndOut) {
  const LoadedMap map = loadMap(kMap4.toStdString());
  const Point2 ws = map.grid.toWorld(*map.start), wg = map.grid.toWorld(*map.goal);
  const QString start = QString("%1,%2").arg(ws.x, 0, 'g', 17).arg(ws.y, 0, 'g', 17);
  const QString goal = QString("%1,%2").arg(wg.x, 0, 'g', 17).arg(wg.y, 0, 'g', 17);
  const CliRun r = runBulldozer({"plan", "--map", kMap4, "--world", "--start", start, "--goal",
                                 goal, "--out", file("w.csv")});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const Path path = readCsv(readText(m_dir / "w.csv"));
  EXPECT_NEAR(path.front().x, ws.x, 1e-5);
  EXPECT_NEAR(path.back().y, wg.y, 1e-5);
}

// --out x.plan / x.waypoints: the same path as a mission file, latitude / longitude through
// --datum; read back, it is the --world CSV's path to within the degE7 rounding (7.9 mm,
// tests/planner/link/plan_files_test.cpp) and the CSV's 6 decimals.
TEST_F(PlanCommand, WritesMissionFilesThroughTheDatum) {
  const QString datum = "48.137154,11.576124,30";
  const CliRun csv = runBulldozer({"plan", "--map", kMap4, "--world", "--out", file("w.csv")});
  ASSERT_EQ(csv.exitCode, 0) << csv.err;
  const Path world = readCsv(readText(m_dir / "w.csv"));
  ASSERT_GE(world.size(), 2u);
  const CliRun plan = runBulldozer(
      {"plan", "--map", kMap4, "--datum", datum, "--autopilot", "px4", "--out", file("m.plan")});
  ASSERT_EQ(plan.exitCode, 0) << plan.err;
  const auto json = nlohmann::json::parse(readText(m_dir / "m.plan"));
  EXPECT_EQ(json["fileType"], "Plan");
  EXPECT_EQ(json["groundStation"], "Bulldozer Studio");
  EXPECT_EQ(json["mission"]["firmwareType"], 12);
  EXPECT_EQ(json["mission"]["vehicleType"], 10);
  const CliRun wpl =
      runBulldozer({"plan", "--map", kMap4, "--datum", datum, "--out", file("m.waypoints")});
  ASSERT_EQ(wpl.exitCode, 0) << wpl.err;
  EXPECT_TRUE(startsWith(readText(m_dir / "m.waypoints"), "QGC WPL 110\n0\t1\t0\t16\t"));
  for (const char* name : {"m.plan", "m.waypoints"}) {
    SCOPED_TRACE(name);
    const mav::MissionFile read =
        mav::readMissionFile(file(name).toStdString(), parseDatum(datum.toStdString(), "datum"));
    ASSERT_EQ(read.worldPath.size(), world.size());
    for (std::size_t i = 0; i < world.size(); ++i)
      EXPECT_LE(distance(read.worldPath[i], world[i]), 0.0079 + 1e-6) << i;
  }
}

// map4 carries its datum: a mission file needs no --datum, and is the map's place on the Earth.
TEST_F(PlanCommand, AMissionFileUsesTheMapsOwnDatum) {
  CliRun r = runBulldozer({"plan", "--map", kMap4, "--out", file("own.plan")});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto read = mav::readMissionFile(file("own.plan").toStdString(),
                                         parseDatum("47.397742,8.545594,0", "datum"));
  ASSERT_FALSE(read.waypoints.empty());
  EXPECT_NEAR(read.waypoints.front().latitude, 47.397742, 0.001);  // map4 is 5 m across
  EXPECT_NEAR(read.waypoints.front().longitude, 8.545594, 0.001);
}

TEST_F(PlanCommand, AMissionFileWithoutADatumExitsOneWithOneLine) {
  const QString out = file("m.plan");
  const QString map3 = test::qSourcePath("maps/map3.yaml");  // no datum
  CliRun r = runBulldozer({"plan", "--map", map3, "--out", out});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.err, "bulldozer plan: --out " + out.toStdString() +
                       ": a QGroundControl plan is in latitude / longitude and needs the map's "
                       "geodetic datum (the map has none: give --datum LAT,LON[,HEADING])\n");
  EXPECT_FALSE(std::filesystem::exists(m_dir / "m.plan"));
  r = runBulldozer({"plan", "--map", map3, "--out", file("m.waypoints")});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_TRUE(contains(r.err, ": a QGC WPL 110 is in latitude / longitude")) << r.err;
  r = runBulldozer(
      {"plan", "--map", kMap4, "--datum", "48.1,11.5", "--autopilot", "inav", "--out", out});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.err,
            "bulldozer plan: --autopilot: unknown autopilot 'inav' (ardupilot, px4 or generic)\n");
  r = runBulldozer({"plan", "--map", kMap4, "--datum", "north", "--out", out});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_TRUE(startsWith(r.err, "bulldozer plan: --datum: ")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(m_dir / "m.plan"));
}

TEST_F(PlanCommand, NoPathExitsTwoAndSaysWhy) {
  // The goal inside an obstacle of the map as given is invalid input (exit 1, README "Bad
  // input"); the planner is not run and no report is written.
  const LoadedMap map = loadMap(kMap4.toStdString());
  Point2 blocked{};
  for (int r = 0; r < map.grid.height() && blocked.x == 0; ++r)
    for (int c = 0; c < map.grid.width(); ++c)
      if (!map.grid.isFree(c, r)) {
        blocked = {c + 0.5, r + 0.5};
        break;
      }
  const CliRun r =
      runBulldozer({"plan", "--map", kMap4, "--goal",
                    QString("%1,%2").arg(blocked.x).arg(blocked.y), "--report", file("r.json")});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_TRUE(contains(r.err, "obstacle")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(m_dir / "r.json"));
  // A robot too wide for the map's passages around the start: the planner says so (exit 2).
  const CliRun wide =
      runBulldozer({"plan", "--map", kMap4, "--robot-radius", "50", "--report", file("w.json")});
  EXPECT_EQ(wide.exitCode, 2);
  EXPECT_TRUE(contains(wide.err, "StartInvalid") || contains(wide.err, "NoPath")) << wide.err;
  const auto report = nlohmann::json::parse(readText(m_dir / "w.json"));
  EXPECT_TRUE(report["status"] == "StartInvalid" || report["status"] == "NoPath") << report;
}

TEST_F(PlanCommand, BadInputExitsOneWithOneLine) {
  for (const QStringList& args : {
           QStringList{"plan", "--map", "/nonexistent/m.yaml"},
           QStringList{"plan"},
           QStringList{"plan", "--map", kMap4, "--population", "0"},
           QStringList{"plan", "--map", kMap4, "--optimizer", "simplex"},
           QStringList{"plan", "--map", kMap4, "--start", "abc"},
           QStringList{"plan", "--map", kMap4, "--start", "500,3"},
           QStringList{"plan", "--map", kMap4, "--planner", "nope"},
           QStringList{"plan", "--map", kMap4, "--bogus", "1"},
       }) {
    const CliRun r = runBulldozer(args);
    EXPECT_EQ(r.exitCode, 1) << args.join(' ').toStdString() << ": " << r.err;
    EXPECT_EQ(lineCount(r.err), 1) << r.err;
  }
  const CliRun r = runBulldozer({"plan", "--map", kMap4, "--population", "0"});
  EXPECT_TRUE(contains(r.err, "--population")) << r.err;
  EXPECT_TRUE(contains(runBulldozer({"plan", "--map", kMap4, "--fill", "x"}).err, "paper|flood"));
}

TEST_F(PlanCommand, HelpListsThePlannersParameters) {
  const CliRun r = runBulldozer({"plan", "--help"});
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_TRUE(startsWith(r.out, "Usage: bulldozer plan --map FILE")) << r.out;
  for (const char* option : {"--block", "--fill", "--connectivity", "--optimizer", "--population",
                             "--iterations", "--seed", "--robot-radius", "--out", "--report"})
    EXPECT_TRUE(contains(r.out, option)) << option;
  const CliRun astar = runBulldozer({"plan", "--planner", "astar", "--help"});
  EXPECT_EQ(astar.exitCode, 0);
  EXPECT_FALSE(contains(astar.out, "--optimizer")) << astar.out;
}

TEST_F(PlanCommand, RunsABaselineThroughTheSameCommand) {
  const CliRun r =
      runBulldozer({"plan", "--map", kMap4, "--planner", "astar", "--out", file("a.csv")});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_GE(readCsv(readText(m_dir / "a.csv")).size(), 2u);
}

// Issue #11: --profile plans for the robot; the report says how close the path came, and where
// the robot does not fit, where the narrowest passage is.
TEST_F(PlanCommand, ProfileP3dxKeepsItsClearanceAndSaysWhereMap3IsTooNarrow) {
  CliRun r =
      runBulldozer({"plan", "--map", kMap4, "--profile", "p3dx", "--report", file("p3dx.json")});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto report = nlohmann::json::parse(readText(m_dir / "p3dx.json"));
  EXPECT_EQ(report["robot"]["profile"], "p3dx");
  EXPECT_EQ(report["parameters"]["robot-radius"], "0.25");
  EXPECT_EQ(report["parameters"]["clearance"], "0.1");
  EXPECT_NEAR(report["clearance"]["wanted_m"].get<double>(), 0.35, 1e-12);
  EXPECT_GE(report["clearance"]["min_m"].get<double>(), 0.35 - 1e-9);
  EXPECT_TRUE(report["clearance"]["met"].get<bool>());
  EXPECT_TRUE(report["clearance"]["at"].contains("world"));

  // --robot-radius overrides the profile's.
  r = runBulldozer({"plan", "--map", kMap4, "--profile", "p3dx", "--robot-radius", "0.1",
                    "--report", file("custom.json")});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  report = nlohmann::json::parse(readText(m_dir / "custom.json"));
  EXPECT_EQ(report["parameters"]["robot-radius"], "0.1");
  EXPECT_EQ(report["robot"]["profile"], "p3dx (custom)");

  // Without a profile: a point, as in the paper.
  r = runBulldozer({"plan", "--map", kMap4, "--report", file("point.json")});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  report = nlohmann::json::parse(readText(m_dir / "point.json"));
  EXPECT_EQ(report["robot"]["radius_m"].get<double>(), 0.0);

  const QString map3 = test::qSourcePath("maps/map3.yaml");
  r = runBulldozer({"plan", "--map", map3, "--profile", "p3dx", "--report", file("narrow.json")});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(contains(r.err, "TooNarrow")) << r.err;
  EXPECT_TRUE(contains(r.err, "0.300 m wide")) << r.err;
  report = nlohmann::json::parse(readText(m_dir / "narrow.json"));
  EXPECT_EQ(report["status"], "TooNarrow");
  EXPECT_NEAR(report["narrowest_passage"]["width_m"].get<double>(), 0.30, 1e-9);

  r = runBulldozer({"plan", "--map", kMap4, "--profile", "nosuch"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_TRUE(contains(r.err, "--profile")) << r.err;
}

}  // namespace
}  // namespace bd
