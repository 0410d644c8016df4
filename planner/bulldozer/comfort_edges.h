// SPDX-License-Identifier: MIT
// The block graph's edges a robot keeping the wanted clearance can take (issue #25, the corridor
// stage with a clearance cost): an edge is comfortable when some orthogonal step across the border
// between its two nodes joins two free pixels that both keep the clearance (ClearanceCost::lack
// is 0). The graph itself is built on the map inflated by the radius alone, where a gap between
// the radius and the radius plus the clearance is open; the path built through it keeps the
// clearance round that gap the long way, so a corridor through it is shorter than its path.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "planner/blocks/block_grid.h"
#include "planner/core/occupancy_grid.h"
#include "planner/paths/clearance_cost.h"

namespace bd {

class ComfortEdges {
 public:
  // One pass over the block borders of `map` (the planning map `blocks` was built on).
  ComfortEdges(const BlockGrid& blocks, const OccupancyGrid& map, const ClearanceCost& cost);

  bool comfortable(int a, int b) const;
  // Every consecutive pair of the chain is a comfortable edge (or one node twice).
  bool comfortable(std::span<const int> chain) const;
  const void* topologyKey() const { return m_topology; }

 private:
  const void* m_topology = nullptr;
  std::vector<std::uint64_t> m_pairs;  // (smaller << 32) | larger, sorted, unique
};

}  // namespace bd
