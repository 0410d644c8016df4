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
#include "planner/planning/parameter_checks.h"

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

bool openDocumentFile(MapDocument& document, const QString& path,
                      const std::string& defaultPlanner) {
#ifndef BULLDOZER_HAVE_MAP_IO
  throw InputError(path.toStdString() + ": this build has no map file support");
#else
  LoadedMap loaded = loadMap(path.toStdString());
  const OccupancyGrid& map = loaded.grid;
  const Point2 start =
      loaded.start.value_or(nearestFreePoint(map, {0.1 * map.width(), 0.9 * map.height()}));
  const Point2 goal =
      loaded.goal.value_or(nearestFreePoint(map, {0.9 * map.width(), 0.1 * map.height()}));
  std::string planner = loaded.planner.empty() ? defaultPlanner : loaded.planner;
  const bool scenario = loaded.format == MapFormat::Scenario;
  if (scenario) {
    if (auto problem = checkPlannerParameters(planner, loaded.parameters, map))
      throw InputError(path.toStdString() + ": parameters: " + *problem);
  }
  document.load(std::move(loaded.grid), start, goal, std::move(planner),
                std::move(loaded.parameters), path);
  return scenario;
#endif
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
