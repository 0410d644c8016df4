// SPDX-License-Identifier: MIT
#include "planner/bulldozer/comfort_edges.h"

#include <algorithm>

namespace bd {
namespace {

std::uint64_t key(int a, int b) {
  const auto lo = static_cast<std::uint64_t>(std::min(a, b));
  const auto hi = static_cast<std::uint64_t>(std::max(a, b));
  return lo << 32 | hi;
}

}  // namespace

ComfortEdges::ComfortEdges(const BlockGrid& blocks, const OccupancyGrid& map,
                           const ClearanceCost& cost)
    : m_topology(blocks.topologyKey()) {
  const int s = blocks.blockSize();
  auto keeps = [&](int x, int y) { return map.isFree(x, y) && cost.lack({x, y}) <= 0.0; };
  auto step = [&](int x0, int y0, int x1, int y1) {
    if (keeps(x0, y0) && keeps(x1, y1))
      m_pairs.push_back(key(blocks.nodeAtCell(x0, y0), blocks.nodeAtCell(x1, y1)));
  };
  // The last column (row) of a block against the next one's first.
  for (int x = s - 1; x + 1 < map.width(); x += s)
    for (int y = 0; y < map.height(); ++y)
      step(x, y, x + 1, y);
  for (int y = s - 1; y + 1 < map.height(); y += s)
    for (int x = 0; x < map.width(); ++x)
      step(x, y, x, y + 1);
  std::sort(m_pairs.begin(), m_pairs.end());
  m_pairs.erase(std::unique(m_pairs.begin(), m_pairs.end()), m_pairs.end());
}

bool ComfortEdges::comfortable(int a, int b) const {
  return a == b || std::binary_search(m_pairs.begin(), m_pairs.end(), key(a, b));
}

bool ComfortEdges::comfortable(std::span<const int> chain) const {
  for (std::size_t k = 1; k < chain.size(); ++k)
    if (!comfortable(chain[k - 1], chain[k]))
      return false;
  return true;
}

}  // namespace bd
