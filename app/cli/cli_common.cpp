// SPDX-License-Identifier: MIT
#include "app/cli/cli_common.h"

#include <QStringList>
#include <cmath>
#include <cstdio>

#include "planner/core/input_error.h"
#include "planner/map/atomic_file.h"

namespace bd::cli {

void printCommandHelp(const QCommandLineParser& parser, const QString& usage) {
  const QString help = parser.helpText();
  std::fputs(qPrintable("Usage: " + usage + help.mid(help.indexOf('\n'))), stdout);
}

LoadedMap loadMapForCli(const QString& path, const MapLoadOptions& options) {
  if (path.isEmpty())
    throw InputError("--map: no map file given");
  return loadMap(path.toStdString(), options);
}

Point2 parsePoint(const QString& text, const QString& optionName, const OccupancyGrid& grid,
                  bool world) {
  const QStringList parts = text.split(',');
  bool okX = false, okY = false;
  double x = 0.0, y = 0.0;
  if (parts.size() == 2) {
    x = parts[0].trimmed().toDouble(&okX);
    y = parts[1].trimmed().toDouble(&okY);
  }
  if (!okX || !okY || !std::isfinite(x) || !std::isfinite(y)) {
    throw InputError(QString("%1: '%2' is not X,Y").arg(optionName, text).toStdString());
  }
  const Point2 pixel = world ? grid.toPixel({x, y}) : Point2{x, y};
  if (!grid.contains(pixel)) {
    throw InputError(QString("%1: %2 lies outside the %3x%4 map%5")
                         .arg(optionName, text)
                         .arg(grid.width())
                         .arg(grid.height())
                         .arg(world ? QString(" (pixel %1,%2)").arg(pixel.x).arg(pixel.y)
                                    : QString(" (pixel units; use --world for metres)"))
                         .toStdString());
  }
  return pixel;
}

namespace {

QString pointText(Point2 p) {
  return QString("%1,%2").arg(p.x, 0, 'g', 17).arg(p.y, 0, 'g', 17);
}

// A start or goal in an occupied or unknown pixel of the map as given is invalid input (exit 1);
// one that is free but within the robot's radius of an obstacle is the planner's to report.
Point2 requireFree(const LoadedMap& map, Point2 p, const QString& where) {
  if (!map.grid.isFree(p)) {
    throw InputError(QString("%1 (pixel %2) lies in an obstacle of %3")
                         .arg(where, pointText(p), QString::fromStdString(map.path))
                         .toStdString());
  }
  return p;
}

}  // namespace

Point2 resolvePoint(const LoadedMap& map, const QString& text, const QString& optionName,
                    const std::optional<Point2>& fallback, bool world) {
  if (!text.isEmpty())
    return requireFree(map, parsePoint(text, optionName, map.grid, world),
                       optionName + ": " + text);
  if (fallback) {
    return requireFree(map, *fallback, QString("the map's default %1").arg(optionName.mid(2)));
  }
  throw InputError(QString("%1 not given and %2 has no default %3")
                       .arg(optionName, QString::fromStdString(map.path),
                            optionName.mid(optionName.startsWith("--") ? 2 : 0))
                       .toStdString());
}

StartGoal resolveStartGoal(const LoadedMap& map, const QString& startText, const QString& goalText,
                           bool world) {
  const StartGoal sg{resolvePoint(map, startText, "--start", map.start, world),
                     resolvePoint(map, goalText, "--goal", map.goal, world)};
  if (sg.start == sg.goal) {
    throw InputError(QString("the goal %1 equals the start: nothing to plan (give another --goal)")
                         .arg(pointText(sg.goal))
                         .toStdString());
  }
  return sg;
}

void writeTextFileAtomically(const std::string& path, const std::string& content) {
  writeFileAtomically(path, content);
}

}  // namespace bd::cli
