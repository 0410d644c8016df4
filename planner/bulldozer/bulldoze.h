// SPDX-License-Identifier: MIT
// The pipeline's field, blocks and fill stages for one goal (planner/bulldozer/stages.h,
// the same functions the planner runs), over a fresh per-map cache and the map as it is: what
// `bulldozer bulldoze` writes and the view renderer shows.
#pragma once

#include "planner/bulldozer/artifacts.h"
#include "planner/core/occupancy_grid.h"
#include "planner/core/planner.h"
#include "planner/field/potential_field.h"
#include "planner/fill/fill.h"

namespace bd {

class PipelineObserver;

// A Success without a path: Result::artifacts holds the field, the blocks (goalBlock: the node
// holding the goal) and the fill; Result::timings the three stages. Throws InputError for a bad
// block size or fill option. `observer` (optional) sees the state after each stage.
Result bulldoze(const OccupancyGrid& map, Point2 goal, int blockSize, Connectivity connectivity,
                const FillOptions& fill, const FieldParameters& field = {},
                PipelineObserver* observer = nullptr);

}  // namespace bd
