// SPDX-License-Identifier: MIT
// A ConstructionRecord (construction_record.h) as a sequence of steps a viewer walks one at a time:
// one step per descent step, one per round of each block's search, one per detour window, one per
// dropped waypoint, one for the taut path when that stage ran; and the path as it stands at any of them. Plain C++, no Qt: the GUI's stepper
// and any other viewer share it.
#pragma once

#include <vector>

#include "planner/bulldozer/construction_record.h"

namespace bd {

enum class ConstructionStage { Descent, Search, Detour, Shortcut, Taut };

struct ConstructionStep {
  ConstructionStage stage = ConstructionStage::Descent;
  int item = 0;  // index into the record's descent, searches, detours or shortcuts; Taut: 0
  int sub = 0;   // Search: the round (0 = initialisation); Detour: the window; else 0
  friend bool operator==(const ConstructionStep&, const ConstructionStep&) = default;
};

// Every step of the record, in the order the pipeline took them.
std::vector<ConstructionStep> constructionSteps(const ConstructionRecord& record);

// The joined points (start, chosen points, goal) with the first `count` detours put in place of
// their segments (a kept-straight one leaves its segment). All of them give record.detoured.
Path pathAfterDetours(const ConstructionRecord& record, int count);

// `detoured` with the first `count` shortcut drops applied in order (each drop removes the
// waypoint equal to `dropped` whose neighbours are `from` and `to`). All of them give the path
// before the taut stage (record.taut.before when it ran), the final path when it did not.
Path pathAfterShortcuts(const ConstructionRecord& record, int count);

// The points chosen in the first `count` block searches (those that found one), in order.
Path chosenPoints(const ConstructionRecord& record, int count);

}  // namespace bd
