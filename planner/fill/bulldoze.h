// SPDX-License-Identifier: MIT
// The first three phases for one goal, without the planner's per-map caches: the potential field
// (the repulsive part over every pixel, the block values as the planner computes them: no
// per-goal pass over the pixels), the blocks and the fill. What `bulldozer bulldoze` writes and the view renderer shows; the
// planner runs the same steps (bulldozer_planner.cpp) reusing what depends only on the map.
#pragma once

#include "planner/blocks/block_grid.h"
#include "planner/core/occupancy_grid.h"
#include "planner/field/potential_field.h"
#include "planner/fill/fill.h"

namespace bd {

struct Bulldozed {
  GoalField field;       // F = a*E + b*sum G on demand (field.full() for every pixel)
  BlockGrid blocks;      // block means before the fill
  int goalNode = 0;      // the block graph node holding the goal
  FillResult fill;
  double fieldMs = 0.0, blocksMs = 0.0, fillMs = 0.0;
};

// Throws InputError for a bad block size or fill option.
Bulldozed bulldoze(const OccupancyGrid& map, Point2 goal, int blockSize, Connectivity connectivity,
                   const FillOptions& fill, const FieldParameters& field = {});

}  // namespace bd
