// SPDX-License-Identifier: MIT
#include "planner/paths/narrow_passage.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <queue>
#include <utility>
#include <vector>

namespace bd {

std::optional<NarrowPassage> narrowestPassage(const ClearanceField& clearance, Point2 start,
                                              Point2 goal, double capPx,
                                              const StopCondition& stop) {
  // Lattice node (i, j) is the point (i / 2, j / 2): pixel corners, edge midpoints and centres.
  const int lw = 2 * clearance.width() + 1, lh = 2 * clearance.height() + 1;
  auto node = [&](Point2 p) {
    const int i = std::clamp(static_cast<int>(std::lround(2 * p.x)), 0, lw - 1);
    const int j = std::clamp(static_cast<int>(std::lround(2 * p.y)), 0, lh - 1);
    return j * lw + i;
  };
  auto pointOf = [&](int n) { return Point2{(n % lw) / 2.0, (n / lw) / 2.0}; };
  std::vector<float> value(static_cast<std::size_t>(lw) * lh, -1.f);  // -1: not computed yet
  auto valueOf = [&](int n) {
    if (value[n] < 0.f)
      value[n] = static_cast<float>(std::min(capPx, clearance.at(pointOf(n), capPx)));
    return static_cast<double>(value[n]);
  };
  // Widest-first search: a node's best is the largest smallest clearance of any way to it.
  std::vector<float> best(value.size(), -1.f);
  std::vector<std::int32_t> parent(value.size(), -1);
  std::priority_queue<std::pair<float, std::int32_t>> open;
  const int s = node(start), t = node(goal);
  best[s] = static_cast<float>(valueOf(s));
  open.push({best[s], s});
  std::size_t pops = 0;
  while (!open.empty()) {
    const auto [b, n] = open.top();
    open.pop();
    if (b < best[n])
      continue;
    if ((++pops & 4095u) == 0 && stop.shouldStop())
      return std::nullopt;
    if (n == t)
      break;
    if (b <= 0.f)
      return std::nullopt;  // only ways through obstacles are left
    const int i = n % lw, j = n / lw;
    const int ni[4] = {i - 1, i + 1, i, i}, nj[4] = {j, j, j - 1, j + 1};
    for (int k = 0; k < 4; ++k) {
      if (ni[k] < 0 || nj[k] < 0 || ni[k] >= lw || nj[k] >= lh)
        continue;
      const int m = nj[k] * lw + ni[k];
      const float through = std::min(b, static_cast<float>(valueOf(m)));
      if (through > best[m]) {
        best[m] = through;
        parent[m] = n;
        open.push({through, m});
      }
    }
  }
  if (best[t] <= 0.f)
    return std::nullopt;
  // The tightest node on the way: the first (from the start) whose clearance is the bottleneck.
  std::vector<int> way;
  for (int n = t; n != -1; n = parent[n])
    way.push_back(n);
  int tightest = way.back();
  for (auto it = way.rbegin(); it != way.rend(); ++it)
    if (valueOf(*it) <= best[t]) {
      tightest = *it;
      break;
    }
  return NarrowPassage{pointOf(tightest), 2.0 * valueOf(tightest)};
}

}  // namespace bd
