// SPDX-License-Identifier: MIT
// The product's own scenario file: a map plus what to do on it. A YAML mapping:
//
//   # Bulldozer Studio scenario
//   map: map4.yaml            # required; relative to this file unless absolute; any map format
//                             # loadMap reads except another scenario
//   start: [12.5, 8.5]        # optional, continuous pixel units (x right, y down, top-left);
//   goal: [45.5, 85.5]        #   overrides the map's own default start/goal
//   datum: [48.1, 11.5, 0]    # optional, where the map lies on the Earth: WGS-84 latitude,
//                             #   longitude of world (0, 0), compass heading of world +y (degrees);
//                             #   overrides the map's own `datum` (planner/core/geo_datum.h)
//   robot: point              # optional, the robot the scenario is made for: point or a robot
//                             #   profile's name (kept as text); overrides the map's own `robot`
//   planner: bulldozer        # optional, a planner registry name
//   parameters:               # optional, name: value (values are kept as text)
//     block: 10
//     fill: paper
//
// Unknown top-level keys are errors (a misspelt `goal` must not be silently ignored).
#pragma once

#include <optional>
#include <string>

#include "planner/map/map_io.h"

namespace bd {

struct ScenarioFile {
  std::string map;  // as written in the file
  std::optional<Point2> start, goal;
  std::optional<GeoDatum> datum;
  std::string robot;  // empty: none named
  std::string planner;
  ParameterSet parameters;
};

ScenarioFile readScenarioFile(const std::string& scenarioPath);

// The scenario with its map loaded; start/goal and the datum fall back to the map's.
LoadedMap loadScenario(const std::string& scenarioPath, const MapLoadOptions& options = {});

// Writes only the scenario file (atomically); `scenario.map` is written as given.
void saveScenarioFile(const std::string& scenarioPath, const ScenarioFile& scenario);

// Saves a whole scenario: the grid as a ROS map beside the scenario (<stem>_map.yaml and
// <stem>_map.pgm, with the start/goal keys and the grid's datum) and the scenario referencing it;
// all three files are written atomically together (a failure leaves every previous file intact).
void saveScenario(const std::string& scenarioPath, const OccupancyGrid& grid,
                  std::optional<Point2> start, std::optional<Point2> goal,
                  const std::string& planner, const ParameterSet& parameters);

}  // namespace bd
