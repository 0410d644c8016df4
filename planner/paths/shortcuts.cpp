// SPDX-License-Identifier: MIT
#include "planner/paths/shortcuts.h"

#include "planner/paths/line_of_sight.h"

namespace bd {

std::size_t applyShortcuts(const OccupancyGrid& map, Path& path, std::vector<SegmentKind>* kinds,
                           const StopCondition& stop, const ClearanceCost* cost,
                           std::vector<ShortcutDrop>* drops) {
  const std::size_t before = path.size();
  std::vector<SegmentKind> localKinds;
  std::vector<SegmentKind>& k = kinds ? *kinds : localKinds;
  if (k.size() + 1 != path.size())
    k.assign(path.empty() ? 0 : path.size() - 1, SegmentKind::Straight);

  // Consecutive duplicates first (keep the first point's outgoing segment kind).
  for (std::size_t i = 1; i < path.size();) {
    if (path[i] == path[i - 1]) {
      if (drops)
        drops->push_back({0, path[i], path[i - 1], i + 1 < path.size() ? path[i + 1] : path[i]});
      path.erase(path.begin() + static_cast<std::ptrdiff_t>(i));
      k.erase(k.begin() + static_cast<std::ptrdiff_t>(i - 1));
    } else {
      ++i;
    }
  }
  bool changed = true;
  int pass = 0;
  while (changed && path.size() > 2 && !stop.shouldStop()) {
    changed = false;
    ++pass;
    for (std::size_t i = 1; i + 1 < path.size();) {
      auto worthIt = [&] {
        return !cost ||
               cost->segment(path[i - 1], path[i + 1]) <=
                   cost->segment(path[i - 1], path[i]) + cost->segment(path[i], path[i + 1]) + 1e-9;
      };
      if (segmentFree(map, path[i - 1], path[i + 1]) && worthIt()) {
        if (drops)
          drops->push_back({pass, path[i], path[i - 1], path[i + 1]});
        path.erase(path.begin() + static_cast<std::ptrdiff_t>(i));
        k.erase(k.begin() + static_cast<std::ptrdiff_t>(i));
        k[i - 1] = SegmentKind::Straight;
        changed = true;
      } else {
        ++i;
      }
    }
  }
  return before - path.size();
}

Path stringPull(const OccupancyGrid& map, const Path& path) {
  if (path.size() <= 2)
    return path;
  Path out{path.front()};
  std::size_t i = 0;
  while (i + 1 < path.size()) {
    std::size_t j = i + 1;
    while (j + 1 < path.size() && segmentFree(map, path[i], path[j + 1]))
      ++j;
    out.push_back(path[j]);
    i = j;
  }
  return out;
}

}  // namespace bd
