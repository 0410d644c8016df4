// SPDX-License-Identifier: MIT
#include "planner/fill/bulldoze.h"

#include <chrono>

namespace bd {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

}  // namespace

Bulldozed bulldoze(const OccupancyGrid& map, Point2 goal, int blockSize, Connectivity connectivity,
                   const FillOptions& fill, const FieldParameters& field) {
  Bulldozed out;
  auto t = Clock::now();
  out.field = GoalField{std::make_shared<const Grid2D<double>>(repulsiveField(map, field)), goal,
                        field};
  const std::vector<double> values =
      blockPotentialMeans(blockMeans(*out.field.repulsive, blockSize), map.width(), map.height(),
                          blockSize, goal, field);
  out.fieldMs = msSince(t);
  t = Clock::now();
  out.blocks = makeBlockTopology(map, blockSize, connectivity).withBlockValues(values);
  out.goalNode = out.blocks.nodeAt(goal);
  out.blocksMs = msSince(t);
  t = Clock::now();
  out.fill = fillBlocks(out.blocks, out.goalNode, fill);
  out.fillMs = msSince(t);
  return out;
}

}  // namespace bd
