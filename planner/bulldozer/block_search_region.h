// SPDX-License-Identifier: MIT
// Where the optimisation stage looks for the point inside one block of the descent.
#pragma once

#include <cstdint>
#include <vector>

#include "planner/optimizers/optimizer.h"
#include "planner/bulldozer/pipeline_state.h"

namespace bd {

// The candidates in node `node`: with Free connectivity the pixels of that free part (a legal step
// joins it to the previous part, so consecutive points are joined locally and a detour between
// them stays short), with a clearance wanted only those with as much of it as the part offers.
// Geometric: the pixels reachable from `previous` without leaving its block and the node's, or
// when there are none (a block the geometric graph entered across a wall) every pixel of the
// start's free component in the block (`fallback` set). `reached` is scratch space.
SearchRegion blockSearchRegion(PipelineState& s, int node, Point2 previous,
                               std::vector<std::uint8_t>& reached, bool* fallback);

}  // namespace bd
