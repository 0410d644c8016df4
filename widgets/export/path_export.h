// SPDX-License-Identifier: MIT
// A planned path as text: CSV (header x,y, continuous pixel units, as `bulldozer plan --out`),
// JSON and YAML in the shape of a ROS nav_msgs/Path (metres in the map frame, each pose's
// orientation along the next segment).
#pragma once

#include <QByteArray>
#include <QString>

#include "planner/core/geometry.h"
#include "planner/core/occupancy_grid.h"

namespace bd {

QByteArray pathToCsv(const Path& path);
QByteArray pathToNavJson(const Path& path, const OccupancyGrid& map,
                         const QString& frameId = "map");
QByteArray pathToNavYaml(const Path& path, const OccupancyGrid& map,
                         const QString& frameId = "map");

// Writes `path` by the extension of `file` (.csv, .json, .yaml/.yml; .plan and .waypoints, the
// QGroundControl and Mission Planner mission files, through the map's datum) atomically.
// Returns an empty string on success, else the problem.
QString writePathFile(const QString& file, const Path& path, const OccupancyGrid& map);

}  // namespace bd
