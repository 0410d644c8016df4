// SPDX-License-Identifier: MIT
// Lower bounds on the block graph's shortest chains (edges: the distance between the two nodes'
// centres, impassable nodes left out), from landmarks (ALT: Goldberg and Harrelson 2005): the
// distance from a few far-apart nodes to every node, so that by the triangle inequality
// d(u, v) >= |d(L, u) - d(L, v)| for every landmark L. Depends only on the map's block topology:
// built once per map (MapCache), read by the corridor stage per goal.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <vector>

#include "planner/blocks/block_grid.h"

namespace bd {

class BlockLandmarks {
 public:
  BlockLandmarks() = default;
  // `count` landmarks, chosen farthest-first in the largest component (the first from a node of it,
  // each next one the node farthest from those chosen): count + 1 Dijkstra passes over the graph.
  BlockLandmarks(const BlockGrid& topology, int count);

  int count() const { return m_count; }
  const std::vector<int>& landmarks() const { return m_landmarks; }
  // A lower bound on the centre-to-centre chain length between nodes u and v (0 when no landmark
  // reaches both, e.g. outside the largest component). Never above the true length.
  double lowerBound(int u, int v) const {
    const double* du = row(u);
    const double* dv = row(v);
    double bound = 0.0;
    for (int k = 0; k < m_count; ++k)
      if (du[k] < kUnreached && dv[k] < kUnreached)
        bound = std::max(bound, std::abs(du[k] - dv[k]));
    // The sums were added in another order than a chain's own: a hair below, never above.
    return std::max(0.0, bound * (1.0 - 1e-12) - 1e-9);
  }
  // The centre-to-centre lengths of node u's edges, in topology.adjacent(u)'s order (infinite to
  // an impassable node): the metric the bounds are for, kept so a search needs no square roots.
  std::span<const double> edgeLengths(int u) const {
    return {m_edges.data() + m_edgeStart[u - 1], m_edges.data() + m_edgeStart[u]};
  }

 private:
  static constexpr double kUnreached = std::numeric_limits<double>::infinity();
  const double* row(int node) const {
    return m_distance.data() + static_cast<std::size_t>(node - 1) * m_count;
  }

  int m_nodes = 0, m_count = 0;
  std::vector<int> m_landmarks;
  std::vector<double> m_distance;  // node-major: [(id - 1) * count + k]; infinite: unreached
  std::vector<double> m_edges;
  std::vector<std::size_t> m_edgeStart;  // node - 1 -> start in m_edges; one past the end
};

}  // namespace bd
