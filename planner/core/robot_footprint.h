// SPDX-License-Identifier: MIT
// The robot's footprint as every planner and view reads it from the parameters: a disc of
// `radius` metres, kept `clearance` metres further from obstacles where the map has room. The one
// reader of the "robot-radius" and "clearance" parameters.
#pragma once

#include "planner/core/parameters.h"

namespace bd {

struct RobotFootprint {
  double radius = 0.0;     // metres; 0: a point robot
  double clearance = 0.0;  // metres beyond the radius

  friend bool operator==(const RobotFootprint&, const RobotFootprint&) = default;
};

// "robot-radius" and "clearance" of `set`, 0 when absent; InputError for a value that is not a
// number ("robot-radius: 'x' is not a number"). Ranges are validate()'s (parameters.h).
RobotFootprint robotFootprint(const ParameterSet& set);

}  // namespace bd
