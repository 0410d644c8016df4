// SPDX-License-Identifier: MIT
// The field cut into non-overlapping square blocks of s pixels (edge blocks may be partial), each
// valued by the mean of all its pixels, as in the paper. Blocks are numbered 1-based, row-major:
// on a 100x100 map with s = 10, block 55's neighbours are 44, 45, 46, 54, 56, 64, 65, 66.
//
// The fill and the descent work on the nodes of a graph. With Geometric connectivity every block
// is one node (node id = block id). With Free connectivity a node is one connected free part of a
// block: a block cut in two by a wall inside it gives two nodes, since a robot in one part cannot
// reach the other without leaving the block. Node ids 1..count() are the blocks themselves (a
// split block's first part, in row-major order of its first pixel, keeps the block's id); the
// further parts of split blocks get the ids count()+1..nodeCount(). On a map where no wall cuts a
// block, nodes and blocks are the same. Every part of a block has the block's value (the mean of
// all its pixels, as the paper defines it).
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "planner/core/geometry.h"
#include "planner/core/grid2d.h"
#include "planner/core/occupancy_grid.h"

namespace bd {

// Geometric: the paper's 8-neighbourhood, every existing neighbour counts (also impassable ones:
//   they appear in neighbours() and in the trace, but the fill never compares against them and the
//   descent never enters them, since a block without a free cell cannot be driven through).
// Free: nodes are the connected free parts of the blocks; two nodes of neighbouring blocks are
//   connected only if a legal free step (no corner cutting) joins them (this is what makes walls
//   thinner than a block work, also inside a block).
enum class Connectivity { Geometric, Free };

class BlockGrid {
 public:
  BlockGrid() = default;

  int blockSize() const { return m_topology ? m_topology->blockSize : 0; }
  int rows() const { return m_topology ? m_topology->rows : 0; }
  int cols() const { return m_topology ? m_topology->cols : 0; }
  int count() const { return rows() * cols(); }  // blocks
  int nodeCount() const { return m_topology ? int(m_topology->nodeBlock.size()) : 0; }

  // Block ids: 1-based, row-major. rowOf, colOf and rect also take a node id (its block's).
  int id(int blockRow, int blockCol) const { return blockRow * cols() + blockCol + 1; }
  int rowOf(int id) const { return (blockOf(id) - 1) / cols(); }
  int colOf(int id) const { return (blockOf(id) - 1) % cols(); }
  int blockAt(Point2 pixel) const;  // 0 when outside the map
  // The node holding a pixel: the free part it lies in, or for a blocked pixel its block's id
  // (so a node's pixels are the free ones that map to it). 0 when outside the map.
  int nodeAt(Point2 pixel) const;
  int nodeAtCell(int x, int y) const;  // (x, y) inside the map
  // The block a node belongs to (the node itself for ids <= count()).
  int blockOf(int node) const { return node <= count() ? node : m_topology->nodeBlock[node - 1]; }
  // Every node of a block, ascending: the block's id first, then its further parts (one entry for
  // an unsplit or impassable block).
  std::vector<int> partsOf(int block) const;
  // The pixel rectangle [x0, x1) x [y0, y1) of a block (of a node's block).
  struct Rect {
    int x0, y0, x1, y1;
  };
  Rect rect(int id) const;
  // Where a node is: the mean of its free pixels' centres (the block's centre when it has none).
  // For a block cut by a wall this lies in the part, not in the wall or the other part.
  Point2 centre(int node) const { return m_topology->centres[node - 1]; }

  // Values per node (index id - 1); every part of a block carries the block's mean.
  double value(int id) const { return m_values[id - 1]; }
  void setValue(int id, double v) { m_values[id - 1] = v; }
  const std::vector<double>& values() const { return m_values; }
  bool passable(int id) const { return m_topology->passable[id - 1] != 0; }  // has a free cell

  // The connected nodes (ascending id). Geometric: the existing 8 neighbouring blocks. Free: the
  // parts of the 8 neighbouring blocks that one legal step (see the .cpp) joins to this part.
  const std::vector<int>& neighbours(int id) const { return m_topology->neighbours[id - 1]; }
  // The same list from one contiguous array (for the graph searches of the fill: no pointer to
  // follow per node).
  std::span<const int> adjacent(int id) const {
    const Topology& t = *m_topology;
    return {t.adjacency.data() + t.adjacencyStart[id - 1],
            t.adjacency.data() + t.adjacencyStart[id]};
  }
  bool connected(int a, int b) const;
  // The connected component of a passable node in the graph of passable nodes (1, 2, ...; 0 for an
  // impassable node), labelled once per map: two passable nodes are joined by some route iff their
  // components are equal. What the fill's reachability reads instead of a search per goal.
  int component(int id) const { return m_topology->component[id - 1]; }
  Connectivity connectivity() const {
    return m_topology ? m_topology->connectivity : Connectivity::Geometric;
  }

  // Which parts and graph these are: equal for two grids that share them (withValues), so a
  // cache of something per node can tell when it was built for another map or block size.
  const void* topologyKey() const { return m_topology.get(); }

  // The same blocks and graph (which depend only on the map), valued on another field of the same
  // size: what a new goal needs, without recomputing the parts and their connections.
  BlockGrid withValues(const Grid2D<double>& field) const;
  // The same from one value per block (index block - 1, e.g. blockPotentialMeans): every part of
  // a block gets its block's value. O(nodes).
  BlockGrid withBlockValues(const std::vector<double>& perBlock) const;

  friend BlockGrid makeBlockTopology(const OccupancyGrid& map, int blockSize,
                                     Connectivity connectivity);

 private:
  struct Topology {
    int blockSize = 0, rows = 0, cols = 0, width = 0, height = 0;
    Connectivity connectivity = Connectivity::Geometric;
    std::vector<int> nodeBlock;                // index node - 1
    std::vector<char> passable;                // index node - 1
    std::vector<std::vector<int>> neighbours;  // index node - 1
    std::vector<int> adjacency;                // every neighbours list, one after the other
    std::vector<int> adjacencyStart;           // node - 1 -> start in adjacency; one past the end
    std::vector<Point2> centres;               // index node - 1
    std::vector<int> component;                // index node - 1, see component()
    std::vector<int> pixelNode;  // Free: node of each pixel of a further part (row-major), else 0;
                                 // empty when no block is cut
  };
  std::shared_ptr<const Topology> m_topology;
  std::vector<double> m_values;
};

BlockGrid makeBlocks(const Grid2D<double>& field, const OccupancyGrid& map, int blockSize,
                     Connectivity connectivity);
// The parts and connections alone (every value 0): what depends only on the map.
BlockGrid makeBlockTopology(const OccupancyGrid& map, int blockSize, Connectivity connectivity);

// The mean of `field` over every pixel of every block (obstacles included), row-major, index
// block - 1 (edge blocks partial).
std::vector<double> blockMeans(const Grid2D<double>& field, int blockSize);

}  // namespace bd
