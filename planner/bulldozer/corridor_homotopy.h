// SPDX-License-Identifier: MIT
// Whether building a path through a second corridor can be left out because it would pull taut
// onto the path already built through the first (issue #25's corridor retry).
//
// The union U of free pixels: the nodes of both chains (block graph nodes from the start's node to
// the goal's), the nodes next to the second chain (a detour is a shortest path in a window and may
// leave its chain's blocks; measured on NarrowGap seed 62, flood fill, where without them the
// descent's detour went through the other gap of the wall and was 0.4 % shorter), and the nodes of
// every free pixel the built path passes through or touches. When U is connected and has no hole,
// every path inside U from the start to the goal slides onto every other inside U: one homotopy
// class. A taut path (taut_path.h, no clearance cost) is the shortest of its class, which is
// unique, so a path built through the second corridor that stays in U pulls taut onto the built
// one. Not a proof for every build: a detour or a shortcut can still leave U (a detour wider than a
// block); measured on the 1082 dumped plans (scripts/compare-paths.sh), none changed.
//
// Measured on the pixels, 4-connected (two pixels touch through their common edge, never through a
// corner alone: a corner point is not free, line_of_sight.h): the Euler characteristic V - E + F
// of U's cell complex (pixels, 4-adjacent pairs, 2x2 squares) is the number of components less the
// number of holes, and the components are counted (a union-find over the nodes, joined where two
// of their pixels touch across a block border). A free pixel outside U counts as a hole's like an
// obstacle (the test is sufficient, not necessary). Each node's own characteristic is measured once
// per block graph (NodeSet); a call looks at the last column and row of every block of U and at
// the pixels the path crosses.
#pragma once

#include <span>
#include <vector>

#include "planner/blocks/block_grid.h"
#include "planner/core/geometry.h"
#include "planner/core/occupancy_grid.h"

namespace bd {

// A set of block graph nodes with an index per member, and each node's own Euler characteristic
// (1 less its holes, measured once per node and kept while the block graph is the same), kept
// between calls: a call costs its members' block borders, not their pixels or a pass over every
// node.
class NodeSet {
 public:
  void assign(const BlockGrid& blocks, const std::vector<int>& nodes);  // duplicates once
  const std::vector<int>& nodes() const { return m_nodes; }
  int index(int node) const { return m_stamp[node] == m_now ? m_index[node] : -1; }
  // The node's pixels, 4-adjacent pairs and 2x2 squares inside its block: V - E + F.
  int innerEuler(const BlockGrid& blocks, const OccupancyGrid& map, int node);

 private:
  std::vector<int> m_nodes, m_index;
  std::vector<unsigned> m_stamp;
  unsigned m_now = 0;
  const void* m_topology = nullptr;
  std::vector<int> m_euler;
  std::vector<char> m_eulerKnown;
};

// True when U (above) of `built` (the chain `path` was built through), `other` (the chain not
// built; Free connectivity's nodes of `blocks`, built on `map`) and `path` is connected without a
// hole. `buffer`: kept between calls on one block graph. False says nothing (the test is
// sufficient, not necessary).
bool oneHomotopyClass(const BlockGrid& blocks, const OccupancyGrid& map, std::span<const int> built,
                      std::span<const int> other, const Path& path, NodeSet& buffer);

}  // namespace bd
