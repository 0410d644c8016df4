// SPDX-License-Identifier: MIT
// What the Bulldozer pipeline keeps between runs on one map: everything that depends only on the
// map, the robot radius and the repulsion (not on the goal). The planner keeps one; bulldoze()
// makes a fresh one per call. Parts are built when a stage first asks for them.
#pragma once

#include <memory>
#include <vector>

#include "planner/blocks/block_grid.h"
#include "planner/core/grid2d.h"
#include "planner/core/occupancy_grid.h"
#include "planner/field/potential_field.h"
#include "planner/paths/clearance.h"
#include "planner/paths/clearance_cost.h"
#include "planner/paths/problem_checks.h"

namespace bd {

struct BulldozerSettings;

class MapCache {
 public:
  // Inflates `map` by `robotRadius` (metres) for planning; the rest is built on demand.
  MapCache(std::shared_ptr<const OccupancyGrid> map, double robotRadius,
           const FieldParameters& field);

  // True when this cache was built for `map` (the same object) with these settings' radius and
  // repulsion.
  bool matches(const std::shared_ptr<const OccupancyGrid>& map,
               const BulldozerSettings& settings) const;

  const OccupancyGrid& map() const { return *m_map; }  // as given
  const std::shared_ptr<const OccupancyGrid>& planningMap() const { return m_planningMap; }
  const FreeComponents& components();
  // b * sum G over the map as given, built when first needed.
  const std::shared_ptr<const Grid2D<double>>& repulsive();
  // The repulsive field's block means for block size s (per map, not per goal).
  const std::vector<double>& repulsiveBlockMeans(int s);
  // Parts and connections for one block size and connectivity (values unused); `reused` says
  // whether they were built before.
  const BlockGrid& blockTopology(int blockSize, Connectivity connectivity, bool* reused);
  const ClearanceField& clearanceField();  // of the map as given
  const ClearanceCost& clearanceCost(double wantPx);

 private:
  std::shared_ptr<const OccupancyGrid> m_map;  // held, so the key's address cannot be reused
  double m_robotRadius = 0.0;
  FieldParameters m_field;
  std::shared_ptr<const OccupancyGrid> m_planningMap;  // after the inflation
  std::unique_ptr<FreeComponents> m_components;
  std::shared_ptr<const Grid2D<double>> m_repulsive;
  std::vector<double> m_repulsiveMeans;
  int m_repulsiveMeansBlockSize = 0;
  BlockGrid m_blocks;
  std::unique_ptr<ClearanceField> m_clearance;
  ClearanceCost m_cost;
};

}  // namespace bd
