// SPDX-License-Identifier: MIT
// Mission files (.plan, .waypoints): the exact text written, paths written and read back through
// the datum, the real files other programs wrote (tests/planner/link/data, README there), and bad
// files with their exact messages.
#include "planner/link/plan_files.h"

#include <gtest/gtest.h>

#include <clocale>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "planner/core/input_error.h"
#include "planner/link/mission_items.h"
#include "tests/planner/map/test_files.h"
#include "tests/support/build_tree.h"

namespace bd::mav {
namespace {

using bd::testing::inputErrorOf;
using bd::testing::TempDir;

const std::string kData = test::sourceDir() + "/tests/planner/link/data/";

// How far a point may move through a file: the files hold the mission's degE7 latitude /
// longitude, and printing those (7 decimals in the plan, 8 in the waypoints) adds nothing. Half a
// degE7 step is 0.5e-7 degrees; a degree is at most a / sqrt(1 - e^2) * pi / 180 = 111694.0 m
// along a meridian (at the poles; 111319.5 m along the equator), so each axis moves at most
// 5.585 mm and the point at most sqrt(2) * 5.585 = 7.90 mm. The tangent plane's own round trip
// adds under 0.1 mm at 1 km from the datum.
const double kMetresPerDegreeMax = 6378137.0 / std::sqrt(1.0 - 0.00669437999014) * M_PI / 180.0;
const double kDegE7Bound = std::sqrt(2.0) * 0.5e-7 * kMetresPerDegreeMax + 1e-4;

// The waypoints' latitude / longitude the mission's items hold (encodeMission's degE7 rounding).
std::vector<GeoPoint> degE7Points(const std::vector<Point2>& path, const GeoDatum& datum) {
  MissionEncoding encoding;
  encoding.frame = MissionFrame::Global;
  encoding.datum = datum;
  std::vector<GeoPoint> points;
  for (const MissionItemInt& item : encodeMission(path, encoding))
    points.push_back({item.x / kDegE7, item.y / kDegE7});
  return points;
}

// A path within 600 m of the datum: a zigzag through (0, 0), with fractions of a millimetre.
std::vector<Point2> testPath() {
  std::vector<Point2> path;
  for (int i = 0; i < 40; ++i)
    path.push_back({-300.0 + 15.37 * i + 0.000123 * i * i, (i % 2 ? 250.5 : -410.25) + 0.7 * i});
  path.push_back({0.0, 0.0});
  path.push_back({599.9996, -0.0004});
  return path;
}

const GeoDatum kDatums[] = {
    {48.137154, 11.576124, 0.0},      // Munich, map y north
    {-35.363261, 149.16523, 37.5},    // ArduPilot's SITL home, rotated
    {69.6492, 18.9553, 270.0},        // Tromso: a degree of longitude is 38.7 km
    {40.0, 179.9995, 0.0},            // the path crosses the antimeridian
    {-0.0000004, -0.0000004, 123.4},  // the equator and the prime meridian
};

// ------------------------------------------------------------------------------------------------
// The text written

TEST(PlanFiles, GoldenQgcPlan) {
  const GeoDatum datum{47.397742, 8.545594, 0.0};  // QGroundControl's PX4 SITL home
  const std::vector<Point2> path = {{0.0, 0.0}, {30.0, 40.0}, {-12.5, 100.0}};
  // The latitudes / longitudes were checked apart from the code (ENU -> ECEF -> Heikkinen's closed
  // form, in Python): 47.3981017808 8.5459914077 and 47.3986414535 8.5454284118.
  // Hand-checked against planfiles.md (1.1-1.3, 1.5, 1.6) and the sample
  // qgc_ArduPilotSITL-ArduRover.plan: keys in byte order, 4 spaces, one array element a line,
  // "[]" for the empty sections, integers without ".0", param4 null, "}\n" at the end.
  EXPECT_EQ(formatQgcPlan(path, datum, Autopilot::ArduPilot), R"({
    "fileType": "Plan",
    "geoFence": {
        "circles": [],
        "polygons": [],
        "version": 2
    },
    "groundStation": "Bulldozer Studio",
    "mission": {
        "cruiseSpeed": 15,
        "firmwareType": 3,
        "globalPlanAltitudeMode": 1,
        "hoverSpeed": 5,
        "items": [
            {
                "AMSLAltAboveTerrain": null,
                "Altitude": 0,
                "AltitudeMode": 1,
                "autoContinue": true,
                "command": 16,
                "doJumpId": 1,
                "frame": 3,
                "params": [
                    0,
                    0,
                    0,
                    null,
                    47.397742,
                    8.545594,
                    0
                ],
                "type": "SimpleItem"
            },
            {
                "AMSLAltAboveTerrain": null,
                "Altitude": 0,
                "AltitudeMode": 1,
                "autoContinue": true,
                "command": 16,
                "doJumpId": 2,
                "frame": 3,
                "params": [
                    0,
                    0,
                    0,
                    null,
                    47.3981018,
                    8.5459914,
                    0
                ],
                "type": "SimpleItem"
            },
            {
                "AMSLAltAboveTerrain": null,
                "Altitude": 0,
                "AltitudeMode": 1,
                "autoContinue": true,
                "command": 16,
                "doJumpId": 3,
                "frame": 3,
                "params": [
                    0,
                    0,
                    0,
                    null,
                    47.3986415,
                    8.5454284,
                    0
                ],
                "type": "SimpleItem"
            }
        ],
        "plannedHomePosition": [
            47.397742,
            8.545594,
            0
        ],
        "vehicleType": 10,
        "version": 2
    },
    "rallyPoints": {
        "points": [],
        "version": 2
    },
    "version": 1
}
)");
  const auto firmware = [&](Autopilot a) {
    return nlohmann::json::parse(formatQgcPlan(path, datum, a))["mission"]["firmwareType"];
  };
  EXPECT_EQ(firmware(Autopilot::Px4), 12);
  EXPECT_EQ(firmware(Autopilot::Generic), 0);
}

TEST(PlanFiles, GoldenWaypointFile) {
  const GeoDatum datum{47.397742, 8.545594, 0.0};
  const std::vector<Point2> path = {{0.0, 0.0}, {30.0, 40.0}, {-12.5, 100.0}};
  // Hand-checked against planfiles.md 2.1-2.3 and Mission Planner's savewaypoints(): home line
  // "0 1 0 16 0 0 0 0" with 6 decimals, items numbered from 1 in frame 3 with 8 decimals (their
  // altitude 6), autocontinue 1, tabs, LF, a final newline.
  EXPECT_EQ(formatWaypointFile(path, datum),
            "QGC WPL 110\n"
            "0\t1\t0\t16\t0\t0\t0\t0\t47.397742\t8.545594\t0.000000\t1\n"
            "1\t0\t3\t16\t0.00000000\t0.00000000\t0.00000000\t0.00000000\t47.39774200\t8.54559400"
            "\t0.000000\t1\n"
            "2\t0\t3\t16\t0.00000000\t0.00000000\t0.00000000\t0.00000000\t47.39810180\t8.54599140"
            "\t0.000000\t1\n"
            "3\t0\t3\t16\t0.00000000\t0.00000000\t0.00000000\t0.00000000\t47.39864150\t8.54542840"
            "\t0.000000\t1\n");
}

TEST(PlanFiles, NumbersIgnoreTheProcessLocale) {
  // Qt sets the C library's locale from the environment; a German one writes "47,39".
  const char* previous = std::setlocale(LC_NUMERIC, nullptr);
  const std::string saved = previous ? previous : "C";
  if (!std::setlocale(LC_NUMERIC, "de_DE.UTF-8") && !std::setlocale(LC_NUMERIC, "fr_FR.UTF-8"))
    GTEST_SKIP() << "no locale with a decimal comma installed (localedef -i de_DE -f UTF-8 "
                    "DIR/de_DE.UTF-8, then run with LOCPATH=DIR)";
  char comma[8];
  std::snprintf(comma, sizeof comma, "%.1f", 1.5);
  ASSERT_STREQ(comma, "1,5");  // the C library now writes a decimal comma
  const GeoDatum datum{47.397742, 8.545594, 0.0};
  const std::string waypoints = formatWaypointFile({{0.0, 0.0}, {30.0, 40.0}}, datum);
  const std::string plan = formatQgcPlan({{0.0, 0.0}, {30.0, 40.0}}, datum, Autopilot::Px4);
  const MissionFile readWaypoints = parseMissionFile(waypoints, "x.waypoints", datum);
  const MissionFile readPlan = parseMissionFile(plan, "x.plan", datum);
  std::setlocale(LC_NUMERIC, saved.c_str());
  EXPECT_NE(waypoints.find("\t47.39810180\t8.54599140\t"), std::string::npos) << waypoints;
  EXPECT_NE(plan.find("47.3981018,"), std::string::npos) << plan;
  EXPECT_DOUBLE_EQ(readWaypoints.waypoints[1].latitude, 47.3981018);
  EXPECT_DOUBLE_EQ(readPlan.waypoints[1].longitude, 8.5459914);
}

// ------------------------------------------------------------------------------------------------
// Round trips

TEST(PlanFiles, PlanRoundTripGivesThePathBackToTheDegE7Rounding) {
  EXPECT_NEAR(kDegE7Bound, 0.0079, 0.0001);
  const std::vector<Point2> path = testPath();
  TempDir dir;
  for (const GeoDatum& datum : kDatums) {
    SCOPED_TRACE(formatDatum(datum));
    const std::string file = dir.file("path.plan");
    writeQgcPlan(file, path, datum, Autopilot::ArduPilot);
    const MissionFile read = readMissionFile(file, datum);
    EXPECT_EQ(read.kind, MissionFileKind::QgcPlan);
    EXPECT_TRUE(read.skipped.empty());
    ASSERT_EQ(read.worldPath.size(), path.size());
    ASSERT_EQ(read.waypoints.size(), path.size());
    const std::vector<GeoPoint> expected = degE7Points(path, datum);
    double worst = 0.0;
    for (std::size_t i = 0; i < path.size(); ++i) {
      // The file's numbers are the degE7 values exactly: the text adds no rounding.
      EXPECT_EQ(read.waypoints[i], expected[i]) << i;
      worst = std::max(worst, distance(read.worldPath[i], path[i]));
    }
    EXPECT_LE(worst, kDegE7Bound);
    ASSERT_TRUE(read.home);
    EXPECT_EQ(*read.home, expected.front());
  }
}

TEST(PlanFiles, WaypointsRoundTripGivesThePathBackToTheDegE7Rounding) {
  const std::vector<Point2> path = testPath();
  TempDir dir;
  for (const GeoDatum& datum : kDatums) {
    SCOPED_TRACE(formatDatum(datum));
    const std::string file = dir.file("path.waypoints");
    writeWaypointFile(file, path, datum);
    const MissionFile read = readMissionFile(file, datum);
    EXPECT_EQ(read.kind, MissionFileKind::Waypoints);
    EXPECT_TRUE(read.skipped.empty());
    ASSERT_EQ(read.worldPath.size(), path.size());
    const std::vector<GeoPoint> expected = degE7Points(path, datum);
    double worst = 0.0;
    for (std::size_t i = 0; i < path.size(); ++i) {
      EXPECT_EQ(read.waypoints[i], expected[i]) << i;  // 8 decimals hold a degE7 value exactly
      worst = std::max(worst, distance(read.worldPath[i], path[i]));
    }
    EXPECT_LE(worst, kDegE7Bound);
    // Home has Mission Planner's 6 decimals (it is not a path point).
    ASSERT_TRUE(read.home);
    EXPECT_NEAR(read.home->latitude, expected.front().latitude, 0.5e-6 + 1e-12);
    EXPECT_NEAR(read.home->longitude, expected.front().longitude, 0.5e-6 + 1e-12);
  }
}

TEST(PlanFiles, FilesHoldTheMissionTheLinkUploads) {
  const GeoDatum datum = kDatums[1];
  const std::vector<Point2> path = testPath();
  const std::vector<MissionItemInt> uploaded =
      encodeMission(path, missionEncodingFor(Autopilot::ArduPilot, datum));
  for (const std::string& text :
       {formatQgcPlan(path, datum, Autopilot::ArduPilot), formatWaypointFile(path, datum)}) {
    const MissionFile read = parseMissionFile(text, "", datum);
    ASSERT_EQ(read.waypoints.size() + 1, uploaded.size());  // ArduPilot's seq 0 is home
    for (std::size_t i = 0; i < read.waypoints.size(); ++i) {
      EXPECT_EQ(std::lround(read.waypoints[i].latitude * kDegE7), uploaded[i + 1].x) << i;
      EXPECT_EQ(std::lround(read.waypoints[i].longitude * kDegE7), uploaded[i + 1].y) << i;
    }
  }
}

TEST(PlanFiles, KindByExtensionElseByContent) {
  EXPECT_EQ(missionFileKindOf("a/b.plan"), MissionFileKind::QgcPlan);
  EXPECT_EQ(missionFileKindOf("B.WAYPOINTS"), MissionFileKind::Waypoints);
  EXPECT_EQ(missionFileKindOf("path.csv"), std::nullopt);
  EXPECT_EQ(missionFileKindOf("mission.txt"), std::nullopt);
  const GeoDatum datum = kDatums[0];
  const std::vector<Point2> path = {{0.0, 0.0}, {5.0, 5.0}};
  EXPECT_EQ(parseMissionFile(formatQgcPlan(path, datum, Autopilot::Px4), "m.json", datum).kind,
            MissionFileKind::QgcPlan);
  EXPECT_EQ(parseMissionFile(formatWaypointFile(path, datum), "m.txt", datum).kind,
            MissionFileKind::Waypoints);
}

TEST(PlanFiles, ReadsCrlfSpacesCommasCommentsAndBlankLines) {
  const GeoDatum datum{40.071377, -105.22979, 0.0};
  const std::string text =
      "\xEF\xBB\xBFQGC WPL 110\r\n"
      "# written by hand\r\n"
      "0 1 0 16 0 0 0 0 40.071377 -105.229790 1583.43 1\r\n"
      "\r\n"
      "1,0,3,16,0,0,0,0,40.071712,-105.229912,0,1\r\n"
      "2\t0\t3\t16  0 , 0\t0 0\t+40.071701\t-105.229294\t0\t1";
  const MissionFile read = parseMissionFile(text, "hand.txt", datum);
  ASSERT_EQ(read.waypoints.size(), 2u);
  EXPECT_DOUBLE_EQ(read.waypoints[0].latitude, 40.071712);
  EXPECT_DOUBLE_EQ(read.waypoints[1].longitude, -105.229294);
  ASSERT_TRUE(read.home);
  EXPECT_DOUBLE_EQ(read.home->latitude, 40.071377);
}

// ------------------------------------------------------------------------------------------------
// Real files (tests/planner/link/data/README.md): counts and coordinates as the files write them

// What each file writes, typed from its text (not computed by the code under test).
struct Sample {
  const char* file;
  GeoDatum datum;  // near the file's home
  MissionFileKind kind;
  std::size_t waypoints;
  GeoPoint first, last, home;
  std::vector<std::string> skipped;  // each after "<path>: "
};

const std::string kOnlyWaypoints = " skipped: only NAV_WAYPOINT (16) items become path points";

const Sample kSamples[] = {
    // items: 16, 16 (frame 0: global AMSL), 178, 19, 16, 16, 16, 20
    {"qgc_ArduPilotSITL-ArduRover.plan",
     {-35.363261, 149.16523, 0.0},
     MissionFileKind::QgcPlan,
     5,
     {-35.3497863, 149.1817532},
     {-35.363261, 149.1321836},
     {-35.363261, 149.16523},
     {"mission.items[2]: DO_CHANGE_SPEED (178)" + kOnlyWaypoints,
      "mission.items[3]: NAV_LOITER_TIME (19)" + kOnlyWaypoints,
      "mission.items[7]: NAV_RETURN_TO_LAUNCH (20)" + kOnlyWaypoints}},
    // items: 22 (takeoff), then 4 waypoints; arrays on one line
    {"qgc_simple_square.plan",
     {47.397742, 8.545594, 0.0},
     MissionFileKind::QgcPlan,
     4,
     {47.398742, 8.546594},
     {47.396742, 8.546594},
     {47.397742, 8.545594},
     {"mission.items[0]: NAV_TAKEOFF (22)" + kOnlyWaypoints}},
    // 20 items: 3 DO_CHANGE_SPEED, 1 LOITER_TURNS, 16 waypoints; no final newline
    {"ardupilot_rover1.txt",
     {40.071377, -105.22979, 0.0},
     MissionFileKind::Waypoints,
     16,
     {40.071289, -105.230057},
     {40.071369, -105.229828},
     {40.071377, -105.229790},
     {"line 3: DO_CHANGE_SPEED (178)" + kOnlyWaypoints,
      "line 7: DO_CHANGE_SPEED (178)" + kOnlyWaypoints,
      "line 13: DO_CHANGE_SPEED (178)" + kOnlyWaypoints,
      "line 21: NAV_LOITER_TURNS (18)" + kOnlyWaypoints}},
    {"ardupilot_rtl.txt",
     {40.071377, -105.22979, 0.0},
     MissionFileKind::Waypoints,
     2,
     {40.071712, -105.229912},
     {40.071701, -105.229294},
     {40.071377, -105.229790},
     {"line 5: NAV_RETURN_TO_LAUNCH (20)" + kOnlyWaypoints}},
    {"ardupilot_simple_mission.txt",
     {-35.363262, 149.165237, 0.0},
     MissionFileKind::Waypoints,
     2,
     {-35.363172, 149.164955},
     {-35.362874, 149.164724},
     {-35.363262, 149.165237},
     {}},
};

void expectAt(const GeoPoint& actual, const GeoPoint& expected, const char* what) {
  EXPECT_DOUBLE_EQ(actual.latitude, expected.latitude) << what;
  EXPECT_DOUBLE_EQ(actual.longitude, expected.longitude) << what;
}

TEST(PlanFiles, ReadsRealFilesFromQgroundcontrolAndArdupilot) {
  for (const Sample& sample : kSamples) {
    SCOPED_TRACE(sample.file);
    const std::string path = kData + sample.file;
    const MissionFile read = readMissionFile(path, sample.datum);
    EXPECT_EQ(read.kind, sample.kind);
    ASSERT_EQ(read.waypoints.size(), sample.waypoints);
    EXPECT_EQ(read.worldPath.size(), sample.waypoints);
    expectAt(read.waypoints.front(), sample.first, "first");
    expectAt(read.waypoints.back(), sample.last, "last");
    ASSERT_TRUE(read.home);
    expectAt(*read.home, sample.home, "home");
    std::vector<std::string> skipped;
    for (const std::string& note : sample.skipped)
      skipped.push_back(path + ": " + note);
    EXPECT_EQ(read.skipped, skipped);
  }
}

TEST(PlanFiles, ReadsTheArduRoverPlansWaypointsThroughTheDatum) {
  const Sample& sample = kSamples[0];
  const MissionFile read = readMissionFile(kData + sample.file, sample.datum);
  ASSERT_EQ(read.worldPath.size(), 5u);
  EXPECT_DOUBLE_EQ(read.waypoints[1].longitude, 149.1982764);  // the frame 0 item
  // The datum is the file's home: the first waypoint lies 1501.93 m east and 1494.85 m north (its
  // ECEF offset on the datum's east and north axes, computed apart from the code, in Python).
  EXPECT_NEAR(read.worldPath.front().x, 1501.93, 0.01);
  EXPECT_NEAR(read.worldPath.front().y, 1494.85, 0.01);
}

// ------------------------------------------------------------------------------------------------
// Bad files: one line naming the file, the line or key, and the problem

const GeoDatum kBadDatum{47.397742, 8.545594, 0.0};
const std::string kHome = "0\t1\t0\t16\t0\t0\t0\t0\t47.397742\t8.545594\t0\t1\n";
const std::string kPoint = "\t0\t3\t16\t0\t0\t0\t0\t47.3981017\t8.5459914\t0\t1\n";

std::string wplError(const std::string& text) {
  return inputErrorOf([&] { parseMissionFile(text, "x.waypoints", kBadDatum); });
}

std::string planError(const std::string& text) {
  return inputErrorOf([&] { parseMissionFile(text, "mission.plan", kBadDatum); });
}

// A valid plan with item 0 replaced by `item` (JSON text).
std::string planWithItem(const std::string& item) {
  return R"({"fileType": "Plan", "groundStation": "QGroundControl", "version": 1,
  "geoFence": {"circles": [], "polygons": [], "version": 2},
  "rallyPoints": {"points": [], "version": 2},
  "mission": {"firmwareType": 3, "version": 2, "plannedHomePosition": [47.39, 8.54, 0],
    "items": [)" +
         item + R"(,
      {"autoContinue": true, "command": 16, "frame": 3, "type": "SimpleItem",
       "params": [0, 0, 0, null, 47.3981017, 8.5459914, 0]}]}})";
}

TEST(PlanFilesBad, WaypointsHeader) {
  EXPECT_EQ(wplError(""), "x.waypoints: line 1: expected 'QGC WPL 110', found an empty file");
  EXPECT_EQ(wplError("\n" + kHome),
            "x.waypoints: line 1: expected 'QGC WPL 110', found an empty line");
  EXPECT_EQ(wplError("QGC WPL 120\n1" + kPoint),
            "x.waypoints: line 1: expected 'QGC WPL 110', found 'QGC WPL 120'");
  EXPECT_EQ(wplError("x,y\n1.5,2.5\n"), "x.waypoints: line 1: expected 'QGC WPL 110', found 'x,y'");
}

TEST(PlanFilesBad, WaypointsFields) {
  const std::string head = "QGC WPL 110\n" + kHome;
  EXPECT_EQ(wplError(head + "1\t0\t3\t16\t0\t0\t0\t0\t47.39\t8.54\t0\n"),
            "x.waypoints: line 3: expected 12 fields (INDEX, CURRENT WP, COORD FRAME, COMMAND, "
            "PARAM1..PARAM7, AUTOCONTINUE), found 11");
  // A decimal comma splits a number in two.
  EXPECT_EQ(wplError(head + "1\t0\t3\t16\t0\t0\t0\t0\t47,39\t8,54\t0\t1\n"),
            "x.waypoints: line 3: expected 12 fields (INDEX, CURRENT WP, COORD FRAME, COMMAND, "
            "PARAM1..PARAM7, AUTOCONTINUE), found 14");
  EXPECT_EQ(wplError(head + "1\t0\t3\t16\t0\t0\t0\t0\tnorth\t8.54\t0\t1\n"),
            "x.waypoints: line 3: PARAM5 (latitude): 'north' is not a number");
  EXPECT_EQ(wplError(head + "1\t0\t3\t16\t0\t0\t0\t0\t95.5\t8.54\t0\t1\n"),
            "x.waypoints: line 3: PARAM5 (latitude): 95.5 is not a latitude in [-90, 90]");
  EXPECT_EQ(wplError(head + "1\t0\t3\t16\t0\t0\t0\t0\t47.39\tinf\t0\t1\n"),
            "x.waypoints: line 3: PARAM6 (longitude): inf is not a longitude in [-180, 180]");
  EXPECT_EQ(wplError(head + "1\t0\t3.0\t16\t0\t0\t0\t0\t47.39\t8.54\t0\t1\n"),
            "x.waypoints: line 3: COORD FRAME: '3.0' is not a whole number in 0..255");
  EXPECT_EQ(wplError(head + "1\t2\t3\t16\t0\t0\t0\t0\t47.39\t8.54\t0\t1\n"),
            "x.waypoints: line 3: CURRENT WP: '2' is not 0 or 1");
  EXPECT_EQ(wplError(head + "1\t0\t3\t16\t0\t0\t0\t0\t47.39\t8.54\t0\ttrue\n"),
            "x.waypoints: line 3: AUTOCONTINUE: 'true' is not 0 or 1");
  EXPECT_EQ(wplError(head + "1" + kPoint + "3" + kPoint),
            "x.waypoints: line 4: INDEX: 3, expected 2 (the lines are numbered 0, 1, 2, ... in "
            "order)");
  EXPECT_EQ(wplError("QGC WPL 110\n1" + kPoint),
            "x.waypoints: line 2: INDEX: 1, expected 0 (the lines are numbered 0, 1, 2, ... in "
            "order)");
  EXPECT_EQ(wplError(head + "1\t0\t1\t16\t0\t0\t0\t0\t12.5\t-3.25\t0\t1\n"),
            "x.waypoints: line 3: COORD FRAME: NAV_WAYPOINT (16) in frame 1 (MAV_FRAME_LOCAL_NED) "
            "is not a latitude / longitude: only the global frames 0, 3, 5, 6, 10 and 11 can be "
            "imported");
  EXPECT_EQ(wplError(head),
            "x.waypoints: no waypoint to import (no NAV_WAYPOINT (16) item after "
            "the home line)");
  EXPECT_EQ(wplError(head + "1\t0\t0\t20\t0\t0\t0\t0\t0\t0\t0\t1\n"),
            "x.waypoints: no waypoint to import (no NAV_WAYPOINT (16) item after the home line)");
}

TEST(PlanFilesBad, PlanStructure) {
  EXPECT_EQ(planError(""),
            "mission.plan: line 1: not valid JSON (syntax error while parsing value - unexpected "
            "end of input; expected '[', '{', or a literal)");
  EXPECT_EQ(planError("{\n  \"fileType\": \"Plan\",\n  \"version\": 1,\n"),
            "mission.plan: line 4: not valid JSON (syntax error while parsing object key - "
            "unexpected end of input; expected string literal)");
  // Found by the mission_file fuzz target: nlohmann throws out_of_range, not parse_error.
  EXPECT_EQ(planError(R"({"version": 1e999})"),
            "mission.plan: not valid JSON (number overflow parsing '1e999')");
  EXPECT_EQ(planError("{\"fileType\": \"" + std::string(300, 'x') + "\n"),
            "mission.plan: line 1: not valid JSON (syntax error while parsing value - invalid "
            "string: control character U+000A (LF) must be escaped to \\u000A or \\n; last read: "
            "'\"" +
                std::string(33, 'x') + "...)");
  EXPECT_EQ(planError("[1, 2]"),
            "mission.plan: expected a JSON object (a QGroundControl plan), found an array");
  EXPECT_EQ(planError(R"({"version": 1})"),
            "mission.plan: fileType: missing (a QGroundControl plan says \"fileType\": \"Plan\")");
  EXPECT_EQ(planError(R"({"fileType": "Mission", "version": 2})"),
            "mission.plan: fileType: expected \"Plan\", found \"Mission\"");
  EXPECT_EQ(planError(R"({"fileType": "Plan", "version": 2})"),
            "mission.plan: version: expected 1 (the plan file version QGroundControl reads), "
            "found 2");
  EXPECT_EQ(planError(R"({"fileType": "Plan", "version": 1})"), "mission.plan: mission: missing");
  EXPECT_EQ(planError(R"({"fileType": "Plan", "version": 1, "mission": {"items": 3}})"),
            "mission.plan: mission.items: expected an array, found 3");
  EXPECT_EQ(planError(R"({"fileType": "Plan", "version": 1, "mission": {"items": []}})"),
            "mission.plan: no waypoint to import (no SimpleItem NAV_WAYPOINT (16) in "
            "mission.items)");
  EXPECT_EQ(planError(R"({"fileType": "Plan", "version": 1,
      "mission": {"plannedHomePosition": [47.39, 8.54], "items": []}})"),
            "mission.plan: mission.plannedHomePosition: expected [latitude, longitude, altitude], "
            "found an array");
  // A key given twice: which one the author meant is not in the file.
  EXPECT_EQ(planError(planWithItem(R"({"autoContinue": true, "command": 16, "frame": 3,
      "type": "SimpleItem", "params": [0, 0, 0, null, 47.39, 8.54, 0], "command": 20})")),
            "mission.plan: mission.items[0]: duplicate key 'command'");
  EXPECT_EQ(planError(R"({"fileType": "Plan", "fileType": "Plan"})"),
            "mission.plan: duplicate key 'fileType'");
}

TEST(PlanFilesBad, PlanItems) {
  EXPECT_EQ(planError(planWithItem(R"({"type": "ComplexItem", "complexItemType": "survey",
      "version": 5})")),
            "mission.plan: mission.items[0]: ComplexItem (survey) is not a waypoint: only "
            "SimpleItem NAV_WAYPOINT (16) items can be imported");
  EXPECT_EQ(planError(planWithItem("42")),
            "mission.plan: mission.items[0]: expected an object, found 42");
  EXPECT_EQ(planError(planWithItem(R"({"type": "missionItem"})")),
            "mission.plan: mission.items[0].type: expected \"SimpleItem\", found \"missionItem\"");
  EXPECT_EQ(planError(planWithItem(R"({"type": "SimpleItem", "frame": 3, "autoContinue": true,
      "params": [0, 0, 0, null, 47.39, 8.54, 0]})")),
            "mission.plan: mission.items[0].command: missing");
  EXPECT_EQ(planError(planWithItem(R"({"type": "SimpleItem", "command": "16", "frame": 3,
      "autoContinue": true, "params": [0, 0, 0, null, 47.39, 8.54, 0]})")),
            "mission.plan: mission.items[0].command: expected a whole number in 0..65535 (a "
            "MAV_CMD), found \"16\"");
  EXPECT_EQ(planError(planWithItem(R"({"type": "SimpleItem", "command": 16, "frame": 3,
      "autoContinue": 1, "params": [0, 0, 0, null, 47.39, 8.54, 0]})")),
            "mission.plan: mission.items[0].autoContinue: expected true or false, found 1");
  // QGroundControl's V2 item form: 4 params and a coordinate.
  EXPECT_EQ(planError(planWithItem(R"({"type": "SimpleItem", "command": 16, "frame": 3,
      "autoContinue": true, "params": [0, 0, 0, 0], "coordinate": [47.39, 8.54, 0]})")),
            "mission.plan: mission.items[0].params: expected 7 values, found 4");
  EXPECT_EQ(planError(planWithItem(R"({"type": "SimpleItem", "command": 178, "frame": 2,
      "autoContinue": true, "params": [1, "fast", -1, 0, 0, 0, 0]})")),
            "mission.plan: mission.items[0].params[1]: expected a number or null, found \"fast\"");
  EXPECT_EQ(planError(planWithItem(R"({"type": "SimpleItem", "command": 16, "frame": 3,
      "autoContinue": true, "params": [0, 0, 0, null, null, 8.54, 0]})")),
            "mission.plan: mission.items[0].params[4]: the latitude is null: a waypoint needs one");
  EXPECT_EQ(planError(planWithItem(R"({"type": "SimpleItem", "command": 16, "frame": 3,
      "autoContinue": true, "params": [0, 0, 0, null, 47.39, 181, 0]})")),
            "mission.plan: mission.items[0].params[5]: 181 is not a longitude in [-180, 180]");
  EXPECT_EQ(planError(planWithItem(R"({"type": "SimpleItem", "command": 16, "frame": 2,
      "autoContinue": true, "params": [0, 0, 0, null, 47.39, 8.54, 0]})")),
            "mission.plan: mission.items[0].frame: NAV_WAYPOINT (16) in frame 2 "
            "(MAV_FRAME_MISSION) is not a latitude / longitude: only the global frames 0, 3, 5, "
            "6, 10 and 11 can be imported");
}

TEST(PlanFilesBad, SkippedItemsAndSectionsAreNamed) {
  std::string plan = planWithItem(R"({"type": "SimpleItem", "command": 1234, "frame": 2,
      "autoContinue": true, "params": [0, 0, 0, 0, 0, 0, 0]})");
  plan.replace(plan.find(R"("polygons": [])"), 14,
               R"("polygons": [{"inclusion": true, "polygon": [[1, 2], [3, 4], [5, 6]]}])");
  plan.replace(plan.find(R"("points": [])"), 12, R"("points": [[1, 2, 3], [4, 5, 6]])");
  const MissionFile read = parseMissionFile(plan, "mission.plan", kBadDatum);
  EXPECT_EQ(read.waypoints.size(), 1u);
  EXPECT_EQ(read.skipped,
            (std::vector<std::string>{
                "mission.plan: mission.items[0]: command 1234 skipped: only NAV_WAYPOINT (16) "
                "items become path points",
                "mission.plan: geoFence: 1 polygon and 0 circles not imported (a path holds no "
                "fence)",
                "mission.plan: rallyPoints: 2 points not imported (a path holds no rally "
                "point)"}));
}

TEST(PlanFilesBad, NoDatum) {
  const std::string text = formatQgcPlan({{0.0, 0.0}, {1.0, 1.0}}, kBadDatum, Autopilot::Px4);
  EXPECT_EQ(inputErrorOf([&] { parseMissionFile(text, "mission.plan", std::nullopt); }),
            "mission.plan: the waypoints are latitude / longitude: placing them on the map needs "
            "the map's geodetic datum (set it in the map, or give --datum LAT,LON[,HEADING])");
  // A bad file is named for what is wrong with it first.
  EXPECT_EQ(inputErrorOf([&] { parseMissionFile("QGC WPL 100\n", "x.waypoints", std::nullopt); }),
            "x.waypoints: line 1: expected 'QGC WPL 110', found 'QGC WPL 100'");
}

TEST(PlanFilesBad, FilesThatCannotBeRead) {
  TempDir dir;
  const std::string missing = dir.file("missing.plan");
  EXPECT_EQ(inputErrorOf([&] { readMissionFile(missing, kBadDatum); }),
            missing + ": cannot open file (No such file or directory)");
  EXPECT_EQ(inputErrorOf([&] { readMissionFile(dir.path().string(), kBadDatum); }),
            dir.path().string() + ": is a directory, not a mission file");
}

TEST(PlanFilesBad, PathsThatCannotBeWritten) {
  EXPECT_EQ(inputErrorOf([] { formatQgcPlan({}, kBadDatum, Autopilot::Px4); }),
            "a mission file needs a path: the path is empty");
  EXPECT_EQ(inputErrorOf([] {
              formatWaypointFile({{0.0, 0.0}, {NAN, 1.0}}, kBadDatum);
            }),
            "waypoint 1: (nan, 1.000000) m is not a finite point");
  TempDir dir;
  const std::string target = dir.file("no_such_dir/x.plan");
  EXPECT_NE(inputErrorOf([&] {
              writeQgcPlan(target, {{0.0, 0.0}}, kBadDatum, Autopilot::Px4);
            }).find(target),
            std::string::npos);
}

}  // namespace
}  // namespace bd::mav
