// SPDX-License-Identifier: MIT
// Every planner by name, so the command line (`--planner NAME`), the GUI and the benchmark can list
// and create them without knowing the classes.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "planner/core/planner.h"

namespace bd {

// Names in a stable order ("bulldozer" first). Empty entries never appear.
std::vector<std::string> plannerNames();

// nullptr for an unknown name.
std::unique_ptr<Planner> makePlanner(const std::string& name);

}  // namespace bd
