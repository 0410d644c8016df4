// SPDX-License-Identifier: MIT
// The stepper's line for one step of a fill trace, translatable:
// "Step k of N: block 55 raised 38.8 -> 1000.0" ("Step 0 of N: before the fill" at 0). The cursor
// itself (values at step k, forward and back) is the planner's bd::TraceCursor.
#pragma once

#include <QString>

#include "planner/fill/trace_cursor.h"

namespace bd {

// `block`: the block holding the raised node when that node is a further part of a block cut by a
// wall ("block 47 (its part node 103)"); 0 when the node is the block itself.
QString describeStep(const FillEvent* event, int k, int count, int block = 0);
inline QString describeStep(const TraceCursor& cursor, int block = 0) {
  return describeStep(cursor.event(cursor.step()), cursor.step(), cursor.stepCount(), block);
}

// Why the literal ramp stopped: "The rule cycles at iteration 9: block 47, raised at iteration 4
// to 995.1, is a local minimum again ...". `block` as in describeStep (the node's block).
QString describeCycle(const FillCycle& cycle, int block);

}  // namespace bd
