// SPDX-License-Identifier: MIT
// Loading maps: one entry point, `loadMap`, that reads every format the product knows and says
// precisely what is wrong with a bad file (bd::InputError naming the file, field and line).
//
// Formats, chosen by content and extension (see README.md, "Map formats"):
//   - ROS map_server YAML (`image:` key) + its PGM/PNG image          -> ros_map_io.h
//   - the product's scenario file (YAML with a `map:` key)            -> scenario_io.h
//   - a plain PNG/PGM/PPM/BMP/JPEG image (dark = occupied)             -> image_map_io.h
//   - a Moving AI benchmark `.map` file                               -> movingai_io.h
#pragma once

#include <optional>
#include <string>

#include "planner/core/geometry.h"
#include "planner/core/occupancy_grid.h"
#include "planner/core/parameters.h"

namespace bd {

enum class MapFormat { RosYaml, Scenario, Image, MovingAi };

// What a map file gives: the grid and, when the file carries them, a default start and goal
// (continuous pixel units), a planner name and planner parameters (scenario files only), and the
// robot the map was made for (ROS YAML and scenario files: `robot: point` or a robot profile's
// name, as written; empty when the file names none).
struct LoadedMap {
  OccupancyGrid grid;
  std::optional<Point2> start, goal;
  std::string robot;
  std::string path;  // the file that was opened (as given)
  ParameterSet parameters;
  std::string planner;  // empty: the caller's default
  MapFormat format = MapFormat::Image;
  std::string mapPath;  // the grid's own file: equals `path` except for scenario files
};

struct MapLoadOptions {
  // Unknown cells (ROS trinary grey, ROS raw values outside 0..100, scale-mode transparency)
  // become Free instead of staying Unknown (which planning treats as blocked).
  bool unknownIsFree = false;
  // ROS scale/raw modes give occupancy values 0..100; a value >= this is Occupied, a lower one
  // Free (nav2's static layer: lethal_threshold 100 with trinary_costmap). 1..100.
  int occupiedAtOrAbove = 100;
  // Plain images: a pixel whose grey level (mean of R, G, B, scaled to 0..255) is below this is
  // Occupied, otherwise Free.
  double imageThreshold = 128.0;
  // Plain images with an alpha channel: a pixel with alpha < 50 % gets this state (a transparent
  // background is empty space by default).
  CellState transparentAs = CellState::Free;
};

// Loads any supported map or scenario file. Throws bd::InputError (message starts with the file
// name) for a missing, unreadable, malformed or truncated file; never returns an empty grid.
LoadedMap loadMap(const std::string& path, const MapLoadOptions& options = {});

// The format loadMap would use for `path` (by extension, and for YAML by its keys).
MapFormat detectMapFormat(const std::string& path);

// Checks that a start/goal read from `file` lies inside the grid; throws InputError otherwise.
void checkInsideMap(const OccupancyGrid& grid, Point2 p, const std::string& file,
                    const std::string& field);

}  // namespace bd
