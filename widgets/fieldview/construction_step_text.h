// SPDX-License-Identifier: MIT
// The stepper's line for one step of the path construction, translatable: what happened and why
// ("Descent 3 of 9: block 45 (40.6) -> block 35 (38.2), the lowest of its 5 passable
// neighbours"). Node ids are shown as their block's id (layout.blockOf).
#pragma once

#include <QString>

#include "planner/bulldozer/construction_steps.h"
#include "widgets/fieldview/fill_scene.h"

namespace bd {

QString describeConstructionStep(const ConstructionRecord& record, const ConstructionStep& step,
                                 const BlockLayout& layout);

// "GWO" -> "the pack follows alpha, beta and delta" etc.: what the method's leaders are.
QString describeLeaders(const std::string& optimizer);

}  // namespace bd
