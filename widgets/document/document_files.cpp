// SPDX-License-Identifier: MIT
#include "widgets/document/document_files.h"

#include <QCoreApplication>
#include <cmath>
#include <limits>

#if __has_include("planner/map/map_io.h")
#include "planner/map/map_io.h"
#include "planner/map/scenario_io.h"
#define BULLDOZER_HAVE_MAP_IO 1
#endif
#include "planner/core/input_error.h"
#include "planner/registry/parameter_checks.h"

namespace bd {

Point2 nearestFreePoint(const OccupancyGrid& map, Point2 p) {
  const Cell c = cellOf(clampToMap(map, p));
  if (map.isFree(c))
    return centreOf(c);
  const int reach = std::max(map.width(), map.height());
  for (int r = 1; r <= reach; ++r) {
    double best = std::numeric_limits<double>::max();
    Cell found{-1, -1};
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx) {
        if (std::abs(dx) != r && std::abs(dy) != r)
          continue;  // the ring at distance r only
        const Cell q{c.col + dx, c.row + dy};
        if (!map.isFree(q))
          continue;
        const double d = std::hypot(dx, dy);
        if (d < best)
          best = d, found = q;
      }
    if (found.col >= 0)
      return centreOf(found);
  }
  return p;
}

QString endpointProblem(const OccupancyGrid& map, Point2 start, Point2 goal) {
  auto where = [](Point2 p) { return QStringLiteral("(%1, %2)").arg(p.x).arg(p.y); };
  if (!map.isFree(start))
    return QCoreApplication::translate("DocumentFiles", "The start %1 lies in an obstacle.")
        .arg(where(start));
  if (!map.isFree(goal))
    return QCoreApplication::translate("DocumentFiles", "The goal %1 lies in an obstacle.")
        .arg(where(goal));
  if (start == goal)
    return QCoreApplication::translate("DocumentFiles", "The goal %1 equals the start.")
        .arg(where(goal));
  return {};
}

DocumentContents readDocumentFile(const QString& path, const std::string& defaultPlanner) {
#ifndef BULLDOZER_HAVE_MAP_IO
  throw InputError(path.toStdString() + ": this build has no map file support");
#else
  LoadedMap loaded = loadMap(path.toStdString());
  DocumentContents c;
  const OccupancyGrid& map = loaded.grid;
  c.start = loaded.start.value_or(nearestFreePoint(map, {0.1 * map.width(), 0.9 * map.height()}));
  c.goal = loaded.goal.value_or(nearestFreePoint(map, {0.9 * map.width(), 0.1 * map.height()}));
  c.plannerName = loaded.planner.empty() ? defaultPlanner : loaded.planner;
  c.scenario = loaded.format == MapFormat::Scenario;
  if (c.scenario) {
    if (auto problem = checkPlannerParameters(c.plannerName, loaded.parameters, map))
      throw InputError(path.toStdString() + ": parameters: " + *problem);
  }
  c.map = std::move(loaded.grid);
  c.parameters = std::move(loaded.parameters);
  c.robot = std::move(loaded.robot);
  return c;
#endif
}

bool openDocumentFile(MapDocument& document, const QString& path,
                      const std::string& defaultPlanner) {
  DocumentContents c = readDocumentFile(path, defaultPlanner);
  document.load(std::move(c.map), c.start, c.goal, std::move(c.plannerName),
                std::move(c.parameters), path);
  return c.scenario;
}

void saveDocumentFile(const MapDocument& document, const QString& path) {
#ifndef BULLDOZER_HAVE_MAP_IO
  throw InputError(path.toStdString() + ": this build has no map file support");
#else
  saveScenario(path.toStdString(), document.map(), document.start(), document.goal(),
               document.plannerName(), document.parameters());
#endif
}

}  // namespace bd
