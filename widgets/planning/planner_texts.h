// SPDX-License-Identifier: MIT
// The planner library's descriptions in the language of the moment. The library says what its
// planners and parameters do in English (for the command line's --help); the window shows them
// through this catalogue, translated like its own strings (context "PlannerText").
#pragma once

#include <QString>
#include <string>

namespace bd {

// `english` (a Planner::description or ParameterSpec::description) translated; as it is when the
// catalogue does not list it.
QString plannerText(const std::string& english);
bool isListedPlannerText(const std::string& english);

}  // namespace bd
