// SPDX-License-Identifier: MIT
// The document's robot, read from its parameters (robot-radius, clearance): a point, one of the
// robot profiles, or a custom one. One reading for the Parameters panel's Robot selector, the
// Robot panel's robot line, the canvas' robot marker and the warning before a path is sent.
#pragma once

#include <QString>
#include <string>

#include "planner/core/parameters.h"

namespace bd {

class MapDocument;

struct DocumentRobot {
  enum class Kind { Point, Profile, Custom };
  Kind kind = Kind::Point;
  std::string profile;     // the profile's name, for Kind::Profile
  double radius = 0.0;     // m, robot-radius (0 when the planner has none)
  double clearance = 0.0;  // m, clearance beyond the radius
  bool isPoint() const { return radius <= 0.0; }
};

// The robot that `parameters` describe for a planner with `specs`.
DocumentRobot robotOf(const ParameterSpecs& specs, const ParameterSet& parameters);
// The robot of the document's planner and parameters.
DocumentRobot documentRobot(const MapDocument& document);

// The key of the Robot selector's item: "point", a profile's name, or "custom".
QString robotKey(const DocumentRobot& robot);
// The robot's name as the user reads it: "Point robot (the paper)", "Pioneer 3-DX", "Custom".
QString robotDisplayName(const DocumentRobot& robot);
// One line: "Pioneer 3-DX, radius 0.25 m, clearance 0.10 m".
QString describeRobot(const DocumentRobot& robot);

}  // namespace bd
