// SPDX-License-Identifier: MIT
#include "planner/paths/corner_index.h"

#include <algorithm>

namespace bd {

CornerIndex::CornerIndex(int width, int height, const std::function<bool(int, int)>& blocked)
    : m_width(width), m_height(height) {
  // above[x], below[x]: square (x, y - 1), (x, y) blocked; column[x + 1]: either, x in -1..width.
  std::vector<char> above(static_cast<std::size_t>(width), 1), below(above.size(), 1);
  std::vector<char> column(static_cast<std::size_t>(width) + 2, 1);
  m_rowStart.reserve(static_cast<std::size_t>(height) + 2);
  for (int y = 0; y <= height; ++y) {
    m_rowStart.push_back(static_cast<int>(m_runs.size()));
    above.swap(below);
    for (int x = 0; x < width; ++x) {
      below[x] = y >= height || blocked(x, y);
      column[x + 1] = above[x] || below[x];
    }
    // Vertex x is a corner when the square column to its left (x - 1) or right (x) is blocked.
    int x = 0;
    while (x <= width) {
      if (!(column[x] || column[x + 1])) {
        ++x;
        continue;
      }
      const int from = x;
      while (x <= width && (column[x] || column[x + 1]))
        ++x;
      m_runs.push_back({from, x - 1});
    }
  }
  m_rowStart.push_back(static_cast<int>(m_runs.size()));
}

std::optional<int> CornerIndex::firstFrom(int y, int x0, int x1) const {
  if (x0 > x1)
    return std::nullopt;
  if (y < 0 || y > m_height || x0 < 0)
    return x0;
  if (x0 <= m_width) {
    const auto begin = m_runs.begin() + m_rowStart[y], end = m_runs.begin() + m_rowStart[y + 1];
    const auto run = std::lower_bound(begin, end, x0, [](const Run& r, int x) { return r.to < x; });
    if (run != end && std::max(run->from, x0) <= x1)
      return std::max(run->from, x0);
  }
  if (x1 > m_width)  // off the grid, right
    return std::max(x0, m_width + 1);
  return std::nullopt;
}

std::optional<int> CornerIndex::lastUpTo(int y, int x0, int x1) const {
  if (x0 > x1)
    return std::nullopt;
  if (y < 0 || y > m_height || x1 > m_width)
    return x1;
  if (x1 >= 0) {
    const auto begin = m_runs.begin() + m_rowStart[y], end = m_runs.begin() + m_rowStart[y + 1];
    // The first run starting beyond x1; the one before it is the last that may hold a corner <= x1.
    auto run = std::upper_bound(begin, end, x1, [](int x, const Run& r) { return x < r.from; });
    if (run != begin && std::min((run - 1)->to, x1) >= x0)
      return std::min((run - 1)->to, x1);
  }
  if (x0 < 0)  // off the grid, left
    return std::min(x1, -1);
  return std::nullopt;
}

}  // namespace bd
