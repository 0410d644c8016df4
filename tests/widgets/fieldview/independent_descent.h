// SPDX-License-Identifier: MIT
// The block descent and its traps written again here, from the paper's definition (README
// "block descent"), without planner/blocks/block_descent.h that the views and the planner share:
// from the start's block step to the lowest enterable neighbour that is strictly lower than the
// block you are in (lowest id on ties) until the goal's block or a block with no lower step.
// Enterable: a block with a free pixel, or the goal's. The geometric version finds the paper's 8
// neighbours and the free pixels from the map itself; the free-connectivity version walks the
// graph of block parts the planner built (its connections are tested in block_grid_test).
#pragma once

#include <algorithm>
#include <vector>

#include "planner/blocks/block_grid.h"
#include "planner/core/occupancy_grid.h"

namespace bd::testing {

// The paper's 8 neighbours of block `id` (1-based, row-major) on a rows x cols grid, ascending.
inline std::vector<int> paperNeighbours(int rows, int cols, int id) {
  const int r = (id - 1) / cols, c = (id - 1) % cols;
  std::vector<int> out;
  for (int dr = -1; dr <= 1; ++dr)
    for (int dc = -1; dc <= 1; ++dc)
      if ((dr || dc) && r + dr >= 0 && r + dr < rows && c + dc >= 0 && c + dc < cols)
        out.push_back((r + dr) * cols + (c + dc) + 1);
  return out;
}

// The paper's blocks: s x s pixels, 1-based row-major ids, edge blocks partial.
struct PaperBlocks {
  const OccupancyGrid& map;
  int s;
  int cols() const { return (map.width() + s - 1) / s; }
  int rows() const { return (map.height() + s - 1) / s; }
  std::vector<int> neighbours(int id) const { return paperNeighbours(rows(), cols(), id); }
  bool hasFreePixel(int id) const {
    const int r = (id - 1) / cols(), c = (id - 1) % cols();
    for (int y = r * s; y < std::min(map.height(), (r + 1) * s); ++y)
      for (int x = c * s; x < std::min(map.width(), (c + 1) * s); ++x)
        if (map.isFree(x, y))
          return true;
    return false;
  }
};

template <class Neighbours, class Enterable>
std::vector<int> descentFrom(int start, int goal, const std::vector<double>& values,
                             Neighbours neighbours, Enterable enterable) {
  std::vector<int> walk{start};
  for (int at = start; at != goal;) {
    int best = 0;
    double bestValue = values[at - 1];  // a step must go strictly lower than here
    for (int n : neighbours(at)) {
      const double v = values[n - 1];
      if (enterable(n) && (v < bestValue || (best != 0 && v == bestValue && n < best))) {
        best = n;
        bestValue = v;
      }
    }
    if (best == 0)
      break;  // a trap
    walk.push_back(best);
    at = best;
  }
  return walk;
}

template <class Neighbours, class Enterable>
std::vector<int> trapsOf(int count, int goal, const std::vector<double>& values,
                         Neighbours neighbours, Enterable enterable) {
  std::vector<int> traps;
  for (int id = 1; id <= count; ++id) {
    if (id == goal || !enterable(id))
      continue;
    bool lower = false;
    for (int n : neighbours(id))
      lower = lower || (enterable(n) && values[n - 1] < values[id - 1]);
    if (!lower)
      traps.push_back(id);
  }
  return traps;
}

// Geometric connectivity (one node per block), everything from the map.
inline std::vector<int> paperDescent(const OccupancyGrid& map, int s, int start, int goal,
                                     const std::vector<double>& values) {
  const PaperBlocks blocks{map, s};
  return descentFrom(
      start, goal, values, [&](int id) { return blocks.neighbours(id); },
      [&](int id) { return id == goal || blocks.hasFreePixel(id); });
}
inline std::vector<int> paperTraps(const OccupancyGrid& map, int s, int goal,
                                   const std::vector<double>& values) {
  const PaperBlocks blocks{map, s};
  return trapsOf(
      blocks.rows() * blocks.cols(), goal, values, [&](int id) { return blocks.neighbours(id); },
      [&](int id) { return id == goal || blocks.hasFreePixel(id); });
}

// Free connectivity: the rule over the planner's graph of block parts.
inline std::vector<int> partDescent(const BlockGrid& graph, int start, int goal,
                                    const std::vector<double>& values) {
  return descentFrom(
      start, goal, values, [&](int id) { return graph.neighbours(id); },
      [&](int id) { return id == goal || graph.passable(id); });
}
inline std::vector<int> partTraps(const BlockGrid& graph, int goal,
                                  const std::vector<double>& values) {
  return trapsOf(
      graph.nodeCount(), goal, values, [&](int id) { return graph.neighbours(id); },
      [&](int id) { return id == goal || graph.passable(id); });
}

}  // namespace bd::testing
