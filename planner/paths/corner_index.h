// SPDX-License-Identifier: MIT
// The obstacle corners of a grid by vertex row: a grid vertex (x, y) is a corner when one of the
// four pixel squares meeting there is blocked (outside the grid counts as blocked). Kept as runs of
// consecutive corner vertices per row, so "the first and the last corner of row y within
// [x0, x1]" is a binary search instead of a scan (the taut path asks that for every row of every
// triangle it pulls). Built once per map (and per wanted clearance) by the planner's MapCache.
#pragma once

#include <functional>
#include <optional>
#include <vector>

namespace bd {

class CornerIndex {
 public:
  CornerIndex() = default;
  // `blocked(c, r)` for the pixels 0 <= c < width, 0 <= r < height.
  CornerIndex(int width, int height, const std::function<bool(int, int)>& blocked);

  int width() const { return m_width; }
  int height() const { return m_height; }
  bool empty() const { return m_rowStart.empty(); }

  // The first corner x >= x0 of vertex row y that is <= x1 (nothing when none). Vertices outside
  // the grid are all corners.
  std::optional<int> firstFrom(int y, int x0, int x1) const;
  // The last corner x <= x1 of vertex row y that is >= x0.
  std::optional<int> lastUpTo(int y, int x0, int x1) const;

 private:
  struct Run {
    int from, to;  // inclusive
  };
  int m_width = 0, m_height = 0;
  std::vector<Run> m_runs;
  std::vector<int> m_rowStart;  // height + 2 entries: row y's runs are [rowStart[y], rowStart[y+1])
};

}  // namespace bd
