// SPDX-License-Identifier: MIT
#include "planner/bulldozer/corridor_homotopy.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace bd {
namespace {

// A pixel that counts as touched when the path passes within this of it (a segment along a pixel
// edge, or through a corner, touches the pixels on both sides).
constexpr double kTouchPx = 1e-9;

// The union's nodes: a pixel's member index, or -1 when it is not a pixel of U.
class Union {
 public:
  Union(const BlockGrid& blocks, const OccupancyGrid& map, NodeSet& set)
      : m_blocks(blocks), m_map(map), m_set(set) {}

  int memberAt(int x, int y) const {
    return m_map.isFree(x, y) ? m_set.index(m_blocks.nodeAtCell(x, y)) : -1;
  }

 private:
  const BlockGrid& m_blocks;
  const OccupancyGrid& m_map;
  const NodeSet& m_set;
};

int root(std::vector<int>& parent, int i) {
  while (parent[i] != i)
    i = parent[i] = parent[parent[i]];
  return i;
}

// Connected (one component) with no hole: Euler characteristic 1 and one component. The pairs
// and 2x2 squares inside a block join pixels of one node (a node is a 4-connected part of its
// block), so they are the nodes' own characteristics; what crosses a block border is counted at
// its top-left pixel, in the last column or row of that pixel's block.
bool simplyConnected(const BlockGrid& blocks, const OccupancyGrid& map, NodeSet& set,
                     const Union& u) {
  std::vector<int> blockIds;
  long euler = 0;
  for (int node : set.nodes()) {
    blockIds.push_back(blocks.blockOf(node));
    euler += set.innerEuler(blocks, map, node);
  }
  std::sort(blockIds.begin(), blockIds.end());
  blockIds.erase(std::unique(blockIds.begin(), blockIds.end()), blockIds.end());
  std::vector<int> parent(set.nodes().size());
  std::iota(parent.begin(), parent.end(), 0);
  int components = static_cast<int>(parent.size());
  auto join = [&](int p, int q) {
    p = root(parent, p);
    q = root(parent, q);
    if (p != q) {
      parent[p] = q;
      --components;
    }
  };
  // A pixel in the last column or row of its block: the pairs and squares it starts that cross.
  auto crossing = [&](int x, int y, bool lastColumn, bool lastRow) {
    const int p = u.memberAt(x, y);
    if (p < 0)
      return;
    const int right = u.memberAt(x + 1, y), down = u.memberAt(x, y + 1);
    if (lastColumn && right >= 0) {
      --euler;
      join(p, right);
    }
    if (lastRow && down >= 0) {
      --euler;
      join(p, down);
    }
    if (right >= 0 && down >= 0 && u.memberAt(x + 1, y + 1) >= 0)
      ++euler;
  };
  for (int block : blockIds) {
    const BlockGrid::Rect r = blocks.rect(block);
    for (int y = r.y0; y < r.y1; ++y)
      crossing(r.x1 - 1, y, true, y == r.y1 - 1);
    for (int x = r.x0; x + 1 < r.x1; ++x)
      crossing(x, r.y1 - 1, false, true);
  }
  return components == 1 && euler == 1;
}

// Adds the node of every free pixel the segment p-q passes through or touches: column by column,
// the rows the segment spans inside the column (a superset of the pixels it crosses).
void addNodesAlong(const BlockGrid& blocks, const OccupancyGrid& map, Point2 p, Point2 q,
                   std::vector<int>& nodes) {
  const double xlo = std::min(p.x, q.x), xhi = std::max(p.x, q.x);
  const double dx = q.x - p.x, dy = q.y - p.y;
  auto yAt = [&](double x) { return p.y + (x - p.x) * dy / dx; };
  for (int cx = static_cast<int>(std::floor(xlo - kTouchPx));
       cx <= static_cast<int>(std::floor(xhi + kTouchPx)); ++cx) {
    double ylo = std::min(p.y, q.y), yhi = std::max(p.y, q.y);
    if (std::abs(dx) > 1e-12) {
      const double x0 = std::clamp(static_cast<double>(cx), xlo, xhi);
      const double x1 = std::clamp(cx + 1.0, xlo, xhi);
      ylo = std::min(yAt(x0), yAt(x1));
      yhi = std::max(yAt(x0), yAt(x1));
    }
    for (int cy = static_cast<int>(std::floor(ylo - kTouchPx));
         cy <= static_cast<int>(std::floor(yhi + kTouchPx)); ++cy)
      if (map.isFree(cx, cy) && (nodes.empty() || nodes.back() != blocks.nodeAtCell(cx, cy)))
        nodes.push_back(blocks.nodeAtCell(cx, cy));
  }
}

}  // namespace

void NodeSet::assign(const BlockGrid& blocks, const std::vector<int>& nodes) {
  const std::size_t size = static_cast<std::size_t>(blocks.nodeCount()) + 1;
  if (m_topology != blocks.topologyKey() || m_stamp.size() != size) {
    m_topology = blocks.topologyKey();
    m_euler.assign(size, 0);
    m_eulerKnown.assign(size, 0);
    m_stamp.assign(size, 0);
    m_index.assign(size, -1);
    m_now = 0;
  }
  if (m_now == ~0u) {
    m_stamp.assign(size, 0);
    m_now = 0;
  }
  ++m_now;
  m_nodes.clear();
  for (int node : nodes)
    if (m_stamp[node] != m_now) {
      m_stamp[node] = m_now;
      m_index[node] = static_cast<int>(m_nodes.size());
      m_nodes.push_back(node);
    }
}

int NodeSet::innerEuler(const BlockGrid& blocks, const OccupancyGrid& map, int node) {
  if (!m_eulerKnown[node]) {  // the whole block, for every part of it
    const BlockGrid::Rect r = blocks.rect(node);
    auto inside = [&](int x, int y) { return x < r.x1 && y < r.y1 && map.isFree(x, y); };
    for (int y = r.y0; y < r.y1; ++y)
      for (int x = r.x0; x < r.x1; ++x) {
        if (!map.isFree(x, y))
          continue;
        const int n = blocks.nodeAtCell(x, y);
        if (!m_eulerKnown[n]) {
          m_eulerKnown[n] = 1;
          m_euler[n] = 0;
        }
        const bool right = inside(x + 1, y), down = inside(x, y + 1);
        m_euler[n] += 1 - right - down + (right && down && inside(x + 1, y + 1));
      }
    m_eulerKnown[node] = 1;  // also a node without a free pixel (never a corridor's)
  }
  return m_euler[node];
}

bool oneHomotopyClass(const BlockGrid& blocks, const OccupancyGrid& map, std::span<const int> built,
                      std::span<const int> other, const Path& path, NodeSet& set) {
  std::vector<int> nodes(built.begin(), built.end());
  nodes.insert(nodes.end(), other.begin(), other.end());
  for (int node : other)  // the nodes next to the corridor not built: where its detours may go
    for (int next : blocks.adjacent(node))
      nodes.push_back(next);
  for (std::size_t k = 1; k < path.size(); ++k)
    addNodesAlong(blocks, map, path[k - 1], path[k], nodes);
  set.assign(blocks, nodes);
  return simplyConnected(blocks, map, set, Union(blocks, map, set));
}

}  // namespace bd
