// SPDX-License-Identifier: MIT
// Issue #26: what the user can do when a plan fails as too narrow for the robot: plan for the
// point robot (the paper's), or for a robot small enough for the narrowest passage. Each fix is
// the document's parameters with another robot, for MapDocument::changeRobot (one undo step).
#pragma once

#include <QString>
#include <vector>

#include "planner/core/parameters.h"
#include "widgets/planning/plan_request.h"

namespace bd {

struct RobotFix {
  QString label;      // the banner button's text: "Robot: Point", "Smaller robot: radius 0.12 m"
  ParameterSet parameters;
};

// The fixes for `response` when it failed as TooNarrow with a narrowest passage, for a planner
// with `specs` and the document's `parameters`; none otherwise.
std::vector<RobotFix> tooNarrowFixes(const PlanResponse& response, const ParameterSpecs& specs,
                                     const ParameterSet& parameters);

// The largest robot radius (metres, rounded down to the centimetre) that passes a passage
// `widthMetres` wide on a grid of `resolution`: the planner wants the grid up to one pixel more
// than the robot's width. 0 when none does.
double radiusThatPasses(double widthMetres, double resolution);

}  // namespace bd
