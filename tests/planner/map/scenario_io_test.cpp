// SPDX-License-Identifier: MIT
#include "planner/map/scenario_io.h"

#include <gtest/gtest.h>

#include <random>

#include "planner/map/ros_map_io.h"
#include "test_files.h"

namespace bd {
namespace {

using testing::inputErrorOf;
using testing::TempDir;
using testing::writeText;

TEST(ScenarioIo, SaveThenLoadRoundTripsEverything) {
  TempDir dir;
  std::mt19937 rng(11);
  OccupancyGrid grid(20, 15, 0.05, MapOrigin{0.5, 0.25, 0.0});
  for (auto& c : grid.cells().data())
    c = static_cast<CellState>(rng() % 3);
  const ParameterSet parameters{{"block", "10"}, {"fill", "flood"}, {"note", "a \"quoted\" text"}};
  saveScenario(dir.file("case.yaml"), grid, Point2{1.5, 2.5}, Point2{18.25, 13.75}, "bulldozer",
               parameters);
  const LoadedMap m = loadMap(dir.file("case.yaml"));
  EXPECT_EQ(m.format, MapFormat::Scenario);
  EXPECT_EQ(m.grid, grid);
  EXPECT_EQ(m.start, (Point2{1.5, 2.5}));
  EXPECT_EQ(m.goal, (Point2{18.25, 13.75}));
  EXPECT_EQ(m.planner, "bulldozer");
  EXPECT_EQ(m.parameters, parameters);
  EXPECT_EQ(m.path, dir.file("case.yaml"));
  EXPECT_EQ(m.mapPath, dir.file("case_map.yaml"));
  // The map it wrote is a ROS map with the same defaults.
  const LoadedMap ros = loadMap(dir.file("case_map.yaml"));
  EXPECT_EQ(ros.grid, grid);
  EXPECT_EQ(ros.start, m.start);
  EXPECT_EQ(dir.entries().size(), 3u);
}

TEST(ScenarioIo, SaveThenLoadKeepsTheGridsDatumInTheMapFile) {
  TempDir dir;
  OccupancyGrid grid(6, 5, 0.05, MapOrigin{-1.0, 2.0, 0.5});
  const GeoDatum datum{-33.86785192837465, 151.20732, 37.000000000000007};
  grid.setDatum(datum);
  saveScenario(dir.file("geo.yaml"), grid, std::nullopt, std::nullopt, "", {});
  const LoadedMap m = loadMap(dir.file("geo.yaml"));
  EXPECT_EQ(m.grid, grid);
  EXPECT_EQ(m.grid.datum(), datum);
  EXPECT_EQ(loadMap(dir.file("geo_map.yaml")).grid.datum(), datum) << "written in the map";
  EXPECT_EQ(readScenarioFile(dir.file("geo.yaml")).datum, std::nullopt) << "not repeated";
}

TEST(ScenarioIo, TheScenariosDatumOverridesTheMaps) {
  TempDir dir;
  OccupancyGrid geo(10, 10);
  geo.setDatum(GeoDatum{48.1, 11.5, 0.0});
  saveRosMap(geo, dir.file("geo.yaml"));
  saveRosMap(OccupancyGrid(10, 10), dir.file("plain.yaml"));
  const auto datumOf = [&](const std::string& scenario) {
    writeText(dir.file("s.yaml"), scenario);
    return loadMap(dir.file("s.yaml")).grid.datum();
  };
  EXPECT_EQ(datumOf("map: geo.yaml\n"), (GeoDatum{48.1, 11.5, 0.0})) << "the map's";
  EXPECT_EQ(datumOf("map: geo.yaml\ndatum: [-33.9, 151.2, -90]\n"),
            (GeoDatum{-33.9, 151.2, 270.0}));
  EXPECT_EQ(datumOf("map: plain.yaml\ndatum: [0, 180, 45]\n"), (GeoDatum{0.0, 180.0, 45.0}));
  EXPECT_EQ(datumOf("map: plain.yaml\n"), std::nullopt);
}

TEST(ScenarioIo, TheScenarioFilesDatumRoundTrips) {
  TempDir dir;
  ScenarioFile s;
  s.map = "m.yaml";
  s.datum = GeoDatum{0.1 + 0.2, -179.99999999999997, 123.456};
  saveScenarioFile(dir.file("s.yaml"), s);
  EXPECT_EQ(readScenarioFile(dir.file("s.yaml")).datum, s.datum);
}

TEST(ScenarioIo, ABadDatumIsOneLineNamingTheScenarioAndTheKey) {
  TempDir dir;
  saveRosMap(OccupancyGrid(10, 10), dir.file("m.yaml"));
  const auto errorFor = [&](const std::string& datum) {
    writeText(dir.file("s.yaml"), "map: m.yaml\ndatum: " + datum + "\n");
    return inputErrorOf([&] { loadMap(dir.file("s.yaml")); });
  };
  const std::string at = dir.file("s.yaml") + ": line 2: ";
  EXPECT_EQ(errorFor("[48.1, 200, 0]"), at + "datum: longitude 200 is outside [-180, 180] degrees");
  EXPECT_EQ(
      errorFor("[-90, 0, 0]"),
      at + "datum: latitude -90 is outside (-89.9, 89.9) degrees (the poles are not supported)");
  EXPECT_EQ(errorFor("[1, 2, 3, 4]"),
            at + "datum: expected a list of 3 numbers, found a list of 4");
  EXPECT_EQ(errorFor("[1, 2, north]"), at + "datum[2]: 'north' is not a number");
}

TEST(ScenarioIo, ScenarioOverridesTheMapDefaults) {
  TempDir dir;
  std::filesystem::create_directories(dir.path() / "maps");
  saveRosMap(OccupancyGrid(10, 10), dir.file("maps/m.yaml"), Point2{1, 1}, Point2{8, 8});
  writeText(dir.file("s.yaml"),
            "# a scenario\nmap: maps/m.yaml\ngoal: [5.5, 4.5]\nparameters:\n  block: 5\n");
  const LoadedMap m = loadMap(dir.file("s.yaml"));
  EXPECT_EQ(m.start, (Point2{1, 1})) << "from the map";
  EXPECT_EQ(m.goal, (Point2{5.5, 4.5})) << "from the scenario";
  EXPECT_EQ(m.parameters.raw("block"), "5");
  EXPECT_TRUE(m.planner.empty());
}

// Issue #26: a map carries the robot it is made for (`robot:`, next to start and goal), a scenario
// may name its own; kept as text (the application applies it, the command line does not).
TEST(ScenarioIo, TheRobotKeyOfTheMapAndOfTheScenario) {
  TempDir dir;
  writeText(dir.file("m.pgm"), std::string("P5\n2 2\n255\n") + std::string(4, '\xfe'));
  writeText(dir.file("m.yaml"),
            "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nrobot: point\n");
  EXPECT_EQ(loadMap(dir.file("m.yaml")).robot, "point");
  writeText(dir.file("s.yaml"), "map: m.yaml\n");
  EXPECT_EQ(loadMap(dir.file("s.yaml")).robot, "point") << "the map's";
  writeText(dir.file("s.yaml"), "map: m.yaml\nrobot: p3dx\n");
  EXPECT_EQ(loadMap(dir.file("s.yaml")).robot, "p3dx") << "the scenario's";
  ScenarioFile written;
  written.map = "m.yaml";
  written.robot = "p3dx";
  saveScenarioFile(dir.file("w.yaml"), written);
  EXPECT_EQ(readScenarioFile(dir.file("w.yaml")).robot, "p3dx");
  saveRosMap(OccupancyGrid(2, 2), dir.file("plain.yaml"));
  EXPECT_EQ(loadMap(dir.file("plain.yaml")).robot, "") << "none named";
}

TEST(ScenarioIo, AnyMapFormatCanBeReferenced) {
  TempDir dir;
  writeText(dir.file("grid.map"), "type octile\nheight 2\nwidth 2\nmap\n.@\n..\n");
  writeText(dir.file("s.yaml"), "map: grid.map\nstart: [0.5, 0.5]\n");
  const LoadedMap m = loadMap(dir.file("s.yaml"));
  EXPECT_EQ(m.grid.state(1, 0), CellState::Occupied);
  EXPECT_EQ(m.start, (Point2{0.5, 0.5}));
}

TEST(ScenarioIo, ErrorsNameTheScenarioAndTheField) {
  TempDir dir;
  saveRosMap(OccupancyGrid(10, 10), dir.file("m.yaml"));
  auto errorFor = [&](const std::string& text) {
    writeText(dir.file("s.yaml"), text);
    return inputErrorOf([&] { loadMap(dir.file("s.yaml")); });
  };
  std::string e = errorFor("map: m.yaml\ngaol: [1, 1]\n");
  EXPECT_NE(e.find("line 2"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'gaol'"), std::string::npos) << e;
  e = errorFor("map: missing.yaml\n");
  EXPECT_EQ(e.rfind(dir.file("s.yaml"), 0), 0u) << e;
  EXPECT_NE(e.find("missing.yaml"), std::string::npos) << e;
  e = errorFor("map: m.yaml\nstart: [1, one]\n");
  EXPECT_NE(e.find("start[1]"), std::string::npos) << e;
  e = errorFor("map: m.yaml\ngoal: [10.5, 1]\n");
  EXPECT_NE(e.find("outside the 10x10 map"), std::string::npos) << e;
  e = errorFor("map: m.yaml\nparameters: [1, 2]\n");
  EXPECT_NE(e.find("parameters"), std::string::npos) << e;
  e = errorFor("map: m.yaml\nparameters:\n  block: [1, 2]\n");
  EXPECT_NE(e.find("parameters.block"), std::string::npos) << e;
  e = errorFor("map: s.yaml\n");
  EXPECT_NE(e.find("itself a scenario"), std::string::npos) << e;
  e = errorFor("map:\n");
  EXPECT_NE(e.find("map"), std::string::npos) << e;
}

TEST(ScenarioIo, FailedSaveLeavesThePreviousScenarioIntact) {
  TempDir dir;
  saveScenario(dir.file("s.yaml"), OccupancyGrid(4, 4), Point2{1, 1}, Point2{2, 2}, "", {});
  const std::string before = testing::readText(dir.file("s.yaml"));
  std::filesystem::remove(dir.file("s_map.pgm"));
  std::filesystem::create_directory(dir.file("s_map.pgm"));
  inputErrorOf([&] {
    saveScenario(dir.file("s.yaml"), OccupancyGrid(5, 5), std::nullopt, std::nullopt, "x", {});
  });
  EXPECT_EQ(testing::readText(dir.file("s.yaml")), before);
  EXPECT_EQ(dir.entries().size(), 3u);
}

}  // namespace
}  // namespace bd
