// SPDX-License-Identifier: MIT
// The fill trace on a terminal: the block values around one block at one step (ids above values,
// as in the paper's block figure), and an interactive stepper reading commands from a stream.
#pragma once

#include <iosfwd>
#include <string>

#include "planner/blocks/block_grid.h"
#include "planner/fill/trace_cursor.h"

namespace bd::cli {

// "Step 3 of 12: block 56 raised 40.6 -> 184.9", "Step 0 of 12: before the fill".
std::string describeStep(const BlockGrid& blocks, const TraceCursor& cursor);

// The (2 radius + 1)^2 blocks around `centre`, clipped at the map: each block's id with a mark
// (* raised at this step, G the goal's block, # impassable) above its value at the cursor's step.
std::string renderBlockWindow(const BlockGrid& blocks, const TraceCursor& cursor, int centre,
                              int goalBlock, int radius = 3);

// The view of the cursor's current step: the description and the window around the raised block
// (the goal's block at step 0).
std::string renderStep(const BlockGrid& blocks, const TraceCursor& cursor, int goalBlock);

// Reads commands line by line until "q" or the end of the input, printing the step after each:
//   n or an empty line: next step   p: previous step   f: first (0)   l: last   K: step K
void runInteractiveStepper(const BlockGrid& blocks, TraceCursor& cursor, int goalBlock,
                           std::istream& in, std::ostream& out);

}  // namespace bd::cli
