// SPDX-License-Identifier: MIT
// Lower bounds on the block graph's shortest chains (edges: the distance between the two nodes'
// centres, impassable nodes left out), from landmarks (ALT: Goldberg and Harrelson 2005): the
// distance from a few far-apart nodes to every node, so that by the triangle inequality
// d(u, v) >= |d(L, u) - d(L, v)| for every landmark L. Depends only on the map's block topology:
// built once per map (MapCache), read by the corridor stage per goal.
#pragma once

#include <vector>

#include "planner/blocks/block_grid.h"

namespace bd {

class BlockLandmarks {
 public:
  BlockLandmarks() = default;
  // `count` landmarks, chosen farthest-first in the largest component (the first from a node of it,
  // each next one the node farthest from those chosen): count + 1 Dijkstra passes over the graph.
  BlockLandmarks(const BlockGrid& topology, int count);

  int count() const { return static_cast<int>(m_landmarks.size()); }
  const std::vector<int>& landmarks() const { return m_landmarks; }
  // A lower bound on the centre-to-centre chain length between nodes u and v (0 when no landmark
  // reaches both, e.g. outside the largest component). Never above the true length.
  double lowerBound(int u, int v) const;

 private:
  int m_nodes = 0;
  std::vector<int> m_landmarks;
  std::vector<double> m_distance;  // landmark k, node id: [k * m_nodes + id - 1]; inf: unreached
};

}  // namespace bd
