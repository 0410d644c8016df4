// SPDX-License-Identifier: MIT
// The planners, their parameters and their choices as the window names them, in the language of
// the moment: "astar" -> "A*", "block" -> "Block size", fill "paper" -> "Paper's ramp". Only what
// is shown changes: the document, the files and the command line keep the keys ("block", "paper").
#pragma once

#include <QString>
#include <string>

namespace bd {

// The planner's name for the user (a registry name: "astar" -> "A*"); the name itself when the
// catalogue does not list it.
QString plannerDisplayName(const std::string& planner);
bool isListedPlanner(const std::string& planner);
// The parameter's name for the user; the key itself when the catalogue does not list it.
QString parameterDisplayName(const std::string& key);
// A choice's name for the user (`parameter` "fill", `value` "paper"); the value itself when the
// catalogue does not list it.
QString choiceDisplayName(const std::string& parameter, const std::string& value);
bool isListedParameter(const std::string& key);
bool isListedChoice(const std::string& parameter, const std::string& value);

}  // namespace bd
