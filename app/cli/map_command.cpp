// SPDX-License-Identifier: MIT
#include "app/cli/map_command.h"

#include <QCommandLineParser>
#include <cmath>
#include <cstdio>

#include "app/cli/cli_common.h"
#include "app/cli/commands.h"
#include "planner/core/input_error.h"
#include "planner/map/inflation.h"
#include "planner/map/ros_map_io.h"
#include "planner/map/scenario_io.h"

namespace bd::cli {

namespace {

const char* formatName(MapFormat f) {
  switch (f) {
    case MapFormat::RosYaml:
      return "ROS map_server YAML";
    case MapFormat::Scenario:
      return "scenario";
    case MapFormat::Image:
      return "image";
    case MapFormat::MovingAi:
      return "Moving AI map";
  }
  return "?";
}

std::string pointLine(const OccupancyGrid& grid, const std::optional<Point2>& p) {
  if (!p)
    return "none";
  const Point2 w = grid.toWorld(*p);
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, "%g, %g px  (world %.4g, %.4g m)%s", p->x, p->y, w.x, w.y,
                grid.isFree(*p) ? "" : "  [not free]");
  return buffer;
}

}  // namespace

int runMapCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Shows a map file's size, resolution, origin, cell counts and default start/goal. Reads ROS "
      "map_server YAML, scenario files, PNG/PGM/BMP images and Moving AI .map files.");
  parser.addHelpOption();
  parser.addOptions({
      {"map", "The map or scenario file.", "FILE"},
      {"inflate", "Grow obstacles by a robot radius (metres, from the obstacle pixels' squares).",
       "METRES"},
      {"unknown-free", "Treat unknown cells as free."},
      {"start", "Start X,Y (pixels; metres with --world) for the saved files.", "X,Y"},
      {"goal", "Goal X,Y (pixels; metres with --world) for the saved files.", "X,Y"},
      {"world", "--start/--goal are in metres in the map's frame."},
      {"save", "Write the (inflated) map as ROS YAML + PGM.", "OUT.yaml"},
      {"save-scenario", "Write a scenario file (and its map beside it).", "OUT.yaml"},
  });
  if (!parser.parse(arguments))
    throw InputError(parser.errorText().toStdString());
  if (parser.isSet("help")) {
    printCommandHelp(parser, "bulldozer map --map FILE [options]");
    return kOk;
  }
  if (!parser.positionalArguments().isEmpty()) {
    throw InputError("unexpected argument '" + parser.positionalArguments().first().toStdString() +
                     "'");
  }
  if (!parser.isSet("map"))
    throw InputError("--map FILE is required (see --help)");

  MapLoadOptions options;
  options.unknownIsFree = parser.isSet("unknown-free");
  LoadedMap map = loadMapForCli(parser.value("map"), options);
  if (parser.isSet("inflate")) {
    bool ok = false;
    const double radius = parser.value("inflate").toDouble(&ok);
    if (!ok || !std::isfinite(radius) || radius < 0.0) {
      throw InputError("--inflate: '" + parser.value("inflate").toStdString() +
                       "' is not a radius >= 0 in metres");
    }
    map.grid = inflate(map.grid, radius);
  }
  const bool world = parser.isSet("world");
  if (parser.isSet("start"))
    map.start = parsePoint(parser.value("start"), "--start", map.grid, world);
  if (parser.isSet("goal"))
    map.goal = parsePoint(parser.value("goal"), "--goal", map.grid, world);

  const OccupancyGrid& g = map.grid;
  std::printf("map:        %s (%s)\n", map.path.c_str(), formatName(map.format));
  if (map.mapPath != map.path)
    std::printf("grid from:  %s\n", map.mapPath.c_str());
  std::printf("size:       %d x %d px, %g m/px (%g x %g m)\n", g.width(), g.height(),
              g.resolution(), g.width() * g.resolution(), g.height() * g.resolution());
  std::printf("origin:     [%g, %g, %g]\n", g.origin().x, g.origin().y, g.origin().yaw);
  std::printf("cells:      %zu free, %zu occupied, %zu unknown\n", g.count(CellState::Free),
              g.count(CellState::Occupied), g.count(CellState::Unknown));
  std::printf("start:      %s\n", pointLine(g, map.start).c_str());
  std::printf("goal:       %s\n", pointLine(g, map.goal).c_str());
  if (!map.planner.empty())
    std::printf("planner:    %s\n", map.planner.c_str());
  for (const auto& [name, value] : map.parameters.values()) {
    std::printf("parameter:  %s = %s\n", name.c_str(), value.c_str());
  }
  if (parser.isSet("save")) {
    const std::string out = parser.value("save").toStdString();
    saveRosMap(g, out, map.start, map.goal);
    std::printf("saved:      %s\n", out.c_str());
  }
  if (parser.isSet("save-scenario")) {
    const std::string out = parser.value("save-scenario").toStdString();
    saveScenario(out, g, map.start, map.goal, map.planner, map.parameters);
    std::printf("saved:      %s\n", out.c_str());
  }
  return kOk;
}

}  // namespace bd::cli
