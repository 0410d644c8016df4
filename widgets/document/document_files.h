// SPDX-License-Identifier: MIT
// Reading a document from any map file and writing it as a scenario (+ ROS YAML + PGM), through
// planner/map's loaders and atomic savers. Errors are bd::InputError naming the file.
#pragma once

#include <QString>
#include <string>

#include "widgets/document/map_document.h"

namespace bd {

// What a map or scenario file holds, read without touching any document: plain values, so a worker
// thread can read it (MainWindow::openFileInBackground).
struct DocumentContents {
  OccupancyGrid map;
  Point2 start, goal;
  std::string plannerName;
  ParameterSet parameters;
  std::string robot;  // the robot the file is made for: "point", a profile's name, or empty
  bool scenario = false;
};

// Reads `path` as openDocumentFile does (the same defaults and checks); throws InputError.
DocumentContents readDocumentFile(const QString& path, const std::string& defaultPlanner);

// Opens `path` into `document` (clearing its history). Without a start or goal in the file, they
// go to free cells near opposite corners. `defaultPlanner` is used when the file names none.
// Returns true when the file is a scenario (it can be saved in place). A scenario's parameters
// are checked against its planner and the map first (parameter_checks.h): a bad value is an
// InputError and `document` is left as it was.
bool openDocumentFile(MapDocument& document, const QString& path,
                      const std::string& defaultPlanner);

// Writes the document as a scenario at `path` (with <stem>_map.yaml and <stem>_map.pgm beside
// it), all files atomically. Does not touch the document.
void saveDocumentFile(const MapDocument& document, const QString& path);

// What is wrong with a start and goal for planning on `map`, as one sentence ("The start (3, 4)
// lies in an obstacle."), empty when both lie in free pixels and differ.
QString endpointProblem(const OccupancyGrid& map, Point2 start, Point2 goal);

// A free cell centre near `p` (searching outwards), or p itself when the map has no free cell.
Point2 nearestFreePoint(const OccupancyGrid& map, Point2 p);

}  // namespace bd
