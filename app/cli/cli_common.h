// SPDX-License-Identifier: MIT
// Helpers every `bulldozer` subcommand uses: loading the map, reading --start/--goal, writing
// output. All of them report bad input as bd::InputError (main() turns it into exit code 1 and one
// line on stderr that names the file, option or value).
#pragma once

#include <QCommandLineParser>
#include <QString>
#include <optional>
#include <string>

#include "planner/core/geometry.h"
#include "planner/core/occupancy_grid.h"
#include "planner/map/map_io.h"

namespace bd::cli {

// Prints the parser's help to stdout with its usage line naming the subcommand, e.g.
// "Usage: bulldozer plan --map FILE [options]" (Qt's own first line names the executable's path).
void printCommandHelp(const QCommandLineParser& parser, const QString& usage);

// Any map or scenario file loadMap reads (ROS YAML, scenario, image, Moving AI .map).
LoadedMap loadMapForCli(const QString& path, const MapLoadOptions& options = {});

// "X,Y" (spaces allowed) in continuous pixel units, or in metres in the map's frame when `world`.
// The point must lie inside the map. Errors: "--start: 'abc' is not X,Y".
Point2 parsePoint(const QString& text, const QString& optionName, const OccupancyGrid& grid,
                  bool world);

// `text` when given (non-empty), else the map's default; InputError when neither exists
// ("--goal not given and maps/x.yaml has no default goal") or when the point lies in an occupied
// or unknown pixel of the map as loaded ("--goal: 31.5,40.5 (pixel ...) lies in an obstacle of
// maps/map4.yaml"). Free but within the robot radius of an obstacle is the planner's StartInvalid
// or GoalInvalid (exit 2), not an input error.
Point2 resolvePoint(const LoadedMap& map, const QString& text, const QString& optionName,
                    const std::optional<Point2>& fallback, bool world);

struct StartGoal {
  Point2 start;
  Point2 goal;
};
// Both points as resolvePoint gives them; a goal equal to the start is invalid input too (there is
// nothing to plan; README, "Bad input").
StartGoal resolveStartGoal(const LoadedMap& map, const QString& startText, const QString& goalText,
                           bool world);

// Writes `content` to `path` through a temporary file and a rename; InputError naming the file
// when it cannot be written (the previous file is left intact).
void writeTextFileAtomically(const std::string& path, const std::string& content);

}  // namespace bd::cli
