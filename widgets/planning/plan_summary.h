// SPDX-License-Identifier: MIT
// Short human-readable lines about a plan for the canvas and the status bar.
#pragma once

#include <QString>

#include "widgets/planning/plan_request.h"

namespace bd {

// "Trapped at (41.5, 17.2)", "No path: ...", "Start in obstacle (3.5, 4.5)", ...; empty on success.
QString failureText(const PlanResponse& response);
// "142.3 px (7.12 m) in 0.41 ms" on success, else the failure text.
QString statusText(const PlanResponse& response);
// Issue #26: the status bar's short line: "7.12 m in 0.41 ms", "No path", "Too narrow: needs
// 0.500 m"; statusText and the planner's own sentence go in its tooltip.
QString shortStatusText(const PlanResponse& response);
// The width the robot needs (twice its radius, metres) when the plan failed as too narrow; 0
// otherwise.
double neededWidthMetres(const PlanResponse& response);

}  // namespace bd
