// SPDX-License-Identifier: MIT
// What a Bulldozer run built on the way to its path, handed back in Result::artifacts (the one
// channel: the command line, the views and the planning worker all read it there): the planning
// map, the field, the blocks, the fill, the descent and, when the problem asked, the record of how
// the path was built.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "planner/blocks/block_grid.h"
#include "planner/bulldozer/construction_record.h"
#include "planner/core/occupancy_grid.h"
#include "planner/field/potential_field.h"
#include "planner/fill/fill.h"

namespace bd {

struct BulldozerArtifacts {
  std::shared_ptr<const OccupancyGrid> planningMap;  // after robot-radius inflation
  GoalField field;  // F = a*E + b*sum G, evaluated on demand (field.full() for every pixel)
  BlockGrid blocks;  // block means before the fill
  // The fill: fill.values (after the fill, index id - 1), its trace, the unreachable blocks and
  // where the literal ramp cycled, if it did.
  FillResult fill;
  std::vector<int> descent;  // block ids from the start's block to the goal's block
  // The blocks the path is built through when the corridor stage chose other than the descent's
  // (empty: the descent's).
  std::vector<int> corridor;
  int startBlock = 0;
  int goalBlock = 0;  // the block graph node holding the goal
  // How the path was built after the fill, when Problem::record asked for it.
  std::optional<ConstructionRecord> construction;
};

}  // namespace bd
