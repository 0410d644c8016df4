// SPDX-License-Identifier: MIT
// ROS map_server maps: a YAML file plus a PGM/PNG image, read with the exact semantics of ROS 2
// nav2_map_server (map_io.cpp), which ROS 1 map_server shares:
//   image            path of the image, relative to the YAML file unless absolute (required)
//   resolution       metres per pixel, > 0 (required)
//   origin           [x, y, yaw]: pose of the lower-left pixel's lower-left corner (required)
//   negate           0/1 (default 0): swap the meaning of white and black
//   occupied_thresh  in [0, 1] (default 0.65)
//   free_thresh      in [0, 1], <= occupied_thresh (default 0.196)
//   mode             trinary (default) | scale | raw
// Per pixel: shade = mean of R, G, B in [0, 1] (in trinary mode an alpha channel, as opacity, is
// averaged in too, as nav2 does); occ = negate ? shade : 1 - shade; then
//   trinary: occ > occupied_thresh -> 100, occ < free_thresh -> 0, otherwise unknown (-1)
//   scale:   not fully opaque -> -1; occ > occupied_thresh -> 100, occ < free_thresh -> 0,
//            otherwise rint((occ - free) / (occupied - free) * 100)
//   raw:     v = round(shade * 255) (negate ignored); 0..100 -> v, otherwise -1
// The value becomes a cell: -1 Unknown (Free with MapLoadOptions::unknownIsFree),
// v >= MapLoadOptions::occupiedAtOrAbove (default 100) Occupied, else Free.
// Bulldozer Studio's extra keys (ROS ignores unknown keys): `start: [x, y]` and `goal: [x, y]`,
// the map's default start and goal in continuous pixel units (x right, y down, from the image's
// top-left corner); and `datum: [LAT, LON, HEADING]`, where the world frame lies on the Earth:
// the WGS-84 latitude and longitude (degrees) of world (0, 0) and the compass heading (degrees
// clockwise from true north) of the world's +y axis (planner/core/geo_datum.h). A map without it
// has no datum. `robot: NAME`, the robot the map was made for (`point`, or a robot profile's name,
// planner/tracking/robot_profile.h), kept as text: the application opens the map with it; the
// command line's robot is its own option.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "planner/map/atomic_file.h"
#include "planner/map/map_io.h"

namespace bd {

enum class RosMapMode { Trinary, Scale, Raw };

struct RosMapMetadata {
  std::string image;  // resolved: relative paths are joined to the YAML's directory
  double resolution = 0.05;
  MapOrigin origin;
  bool negate = false;
  double occupiedThresh = 0.65;
  double freeThresh = 0.196;
  RosMapMode mode = RosMapMode::Trinary;
  std::optional<Point2> start, goal;
  std::optional<GeoDatum> datum;
  std::string robot;  // empty: none named
};

// Reads and checks the YAML only (InputError for a missing/ill-typed/out-of-range field).
RosMapMetadata readRosMapMetadata(const std::string& yamlPath);

// The ROS occupancy value (-1, 0..100) of one pixel: `grey` is the mean of its colour channels and
// `alpha` its opacity, both in [0, 1]; `hasAlpha` whether the image has an alpha channel.
int rosOccupancyValue(double grey, double alpha, bool hasAlpha, const RosMapMetadata& meta);
CellState cellFromRosValue(int value, const MapLoadOptions& options);

LoadedMap loadRosMap(const std::string& yamlPath, const MapLoadOptions& options = {});

// Writes `yamlPath` and an 8-bit PGM beside it (same stem, `.pgm`): trinary, negate 0,
// occupied_thresh 0.65, free_thresh 0.196; Free 254, Occupied 0, Unknown 205 (as ROS map_saver);
// plus the start/goal keys when given and the grid's datum when it has one. Atomic: on failure the
// previous files are intact.
void saveRosMap(const OccupancyGrid& grid, const std::string& yamlPath,
                std::optional<Point2> start = std::nullopt,
                std::optional<Point2> goal = std::nullopt);

// The files saveRosMap writes (image first, then the YAML), for callers that save more files
// together (scenario_io).
std::vector<PendingFile> rosMapFiles(const OccupancyGrid& grid, const std::string& yamlPath,
                                     std::optional<Point2> start, std::optional<Point2> goal);

}  // namespace bd
