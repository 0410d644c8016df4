// SPDX-License-Identifier: MIT
// Checks on a planner's parameters that need the map, and the whole check a scenario file's
// parameters get before anything is planned or opened.
#pragma once

#include <optional>
#include <string>

#include "planner/core/occupancy_grid.h"
#include "planner/core/parameters.h"

namespace bd {

// A block larger than the map (its larger side) is meaningless when the user asks for it: "block:
// 500 px is larger than the 100x100 map". Nothing when `blockSize` fits. (The planner itself takes
// any block: the default 10 px on a map smaller than that is one block covering the map.)
std::optional<std::string> checkBlockSize(int blockSize, const OccupancyGrid& map);

// The parameters `set` for the planner named `plannerName` on `map` (nothing to check for a name
// the registry does not know): an unknown
// parameter name, a value that is not a number (also nan, inf), out of its range (also negative
// where the table's minimum is 0) or of the wrong type, and a `block` given in `set` that is larger
// than the map. Returns the first problem ("block: 'nan' is not a number"), nothing when all are
// valid.
std::optional<std::string> checkPlannerParameters(const std::string& plannerName,
                                                  const ParameterSet& set,
                                                  const OccupancyGrid& map);

}  // namespace bd
