// SPDX-License-Identifier: MIT
// What the Bulldozer pipeline keeps between runs on one map: everything that depends only on the
// map, the robot radius and the repulsion (not on the goal). The planner keeps one; bulldoze()
// makes a fresh one per call. Parts are built when a stage first asks for them.
#pragma once

#include <memory>
#include <vector>

#include "planner/blocks/block_grid.h"
#include "planner/blocks/block_landmarks.h"
#include "planner/bulldozer/comfort_edges.h"
#include "planner/bulldozer/corridor_homotopy.h"
#include "planner/core/grid2d.h"
#include "planner/core/occupancy_grid.h"
#include "planner/field/potential_field.h"
#include "planner/paths/clearance.h"
#include "planner/paths/clearance_cost.h"
#include "planner/paths/corner_index.h"
#include "planner/paths/problem_checks.h"

namespace bd {

struct BulldozerSettings;

// The corridor stage's search buffers, one entry per block graph node, kept between runs so a
// search costs the nodes it reaches, not a pass over all of them: an entry counts only when its
// stamp is the run's (begin() moves the stamp on).
struct CorridorBuffers {
  std::vector<double> g, h;
  std::vector<int> parent;
  std::vector<unsigned> reached, closed;  // stamps
  unsigned stamp = 0;
  NodeSet homotopy;  // the taut stage's test that two corridors are one class

  void begin(std::size_t nodes) {
    if (reached.size() != nodes || stamp == ~0u) {
      g.assign(nodes, 0.0);
      h.assign(nodes, 0.0);
      parent.assign(nodes, 0);
      reached.assign(nodes, 0);
      closed.assign(nodes, 0);
      stamp = 0;
    }
    ++stamp;
  }
};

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
  // Landmark lower bounds on the block graph of the last blockTopology (the corridor stage's).
  const BlockLandmarks& blockLandmarks();
  CorridorBuffers& corridorBuffers() { return m_corridorBuffers; }
  const ClearanceField& clearanceField();  // of the map as given
  const ClearanceCost& clearanceCost(double wantPx);
  // The taut path's corner indexes (planner/paths/taut_path.h) on the planning map: its blocked
  // pixels, and those with the pixels short of clearanceCost(wantPx)'s clearance.
  const CornerIndex& corners();
  const CornerIndex& comfortCorners(double wantPx);
  // The edges of the last blockTopology that keep clearanceCost(wantPx)'s clearance (the corridor
  // stage's, comfort_edges.h).
  const ComfortEdges& comfortEdges(double wantPx);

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
  std::unique_ptr<BlockLandmarks> m_landmarks;  // of m_blocks
  CorridorBuffers m_corridorBuffers;
  std::unique_ptr<ClearanceField> m_clearance;
  ClearanceCost m_cost;
  std::unique_ptr<CornerIndex> m_corners;
  std::unique_ptr<CornerIndex> m_comfortCorners;
  double m_comfortCornersWantPx = 0.0;
  std::unique_ptr<ComfortEdges> m_comfortEdges;
  double m_comfortEdgesWantPx = 0.0;
};

}  // namespace bd
