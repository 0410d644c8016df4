// SPDX-License-Identifier: MIT
#include "planner/bulldozer/construction_steps.h"

#include <algorithm>

namespace bd {

std::vector<ConstructionStep> constructionSteps(const ConstructionRecord& record) {
  std::vector<ConstructionStep> steps;
  for (std::size_t i = 0; i < record.descent.size(); ++i)
    steps.push_back({ConstructionStage::Descent, static_cast<int>(i), 0});
  for (std::size_t i = 0; i < record.searches.size(); ++i) {
    const int rounds = static_cast<int>(record.searches[i].history.rounds.size());
    for (int r = 0; r < std::max(1, rounds); ++r)
      steps.push_back({ConstructionStage::Search, static_cast<int>(i), r});
  }
  for (std::size_t i = 0; i < record.detours.size(); ++i) {
    const int windows = static_cast<int>(record.detours[i].windows.size());
    for (int w = 0; w < std::max(1, windows); ++w)
      steps.push_back({ConstructionStage::Detour, static_cast<int>(i), w});
  }
  for (std::size_t i = 0; i < record.shortcuts.size(); ++i)
    steps.push_back({ConstructionStage::Shortcut, static_cast<int>(i), 0});
  if (record.taut.ran)
    steps.push_back({ConstructionStage::Taut, 0, 0});
  return steps;
}

Path pathAfterDetours(const ConstructionRecord& record, int count) {
  const Path& joined = record.joined;
  if (joined.empty())
    return {};
  Path path{joined.front()};
  std::size_t next = 0;  // the next detour record to look at
  const auto limit = static_cast<std::size_t>(std::clamp<int>(count, 0, record.detours.size()));
  for (std::size_t s = 0; s + 1 < joined.size(); ++s) {
    const DetourRecord* detour = nullptr;
    if (next < limit && record.detours[next].segment == static_cast<int>(s))
      detour = &record.detours[next++];
    if (detour && !detour->keptStraight && detour->detour.size() >= 2) {
      path.insert(path.end(), detour->detour.begin() + 1, detour->detour.end());
    } else {
      path.push_back(joined[s + 1]);
    }
  }
  return path;
}

Path pathAfterShortcuts(const ConstructionRecord& record, int count) {
  Path path = record.detoured;
  const int limit = std::clamp<int>(count, 0, record.shortcuts.size());
  for (int k = 0; k < limit; ++k) {
    const ShortcutDrop& drop = record.shortcuts[k];
    for (std::size_t i = 1; i + 1 < path.size(); ++i)
      if (path[i] == drop.dropped && path[i - 1] == drop.from && path[i + 1] == drop.to) {
        path.erase(path.begin() + static_cast<std::ptrdiff_t>(i));
        break;
      }
  }
  return path;
}

Path chosenPoints(const ConstructionRecord& record, int count) {
  Path points;
  const int limit = std::clamp<int>(count, 0, record.searches.size());
  for (int k = 0; k < limit; ++k)
    if (record.searches[k].found)
      points.push_back(record.searches[k].chosen);
  return points;
}

}  // namespace bd
