// SPDX-License-Identifier: MIT
// The Compare dock's colours: one per entry of the dock (compareEntries(), 13), every pair clearly
// apart (issue #26: GWO and A* were both blue, PSO and PRM both orange when the colour went by
// the row). The planners ticked by default get Okabe and Ito's colour-blind-safe palette (Okabe &
// Ito 2008, "Color Universal Design", without its faint yellow), the others Tableau 10's brown,
// purple, olive, red and green and a navy; the least CIE76 distance of a pair is 26. Past the
// palette the colours repeat dashed, then dotted.
#pragma once

#include <QColor>

namespace bd {

struct CompareEntry;

inline constexpr int kComparePaletteSize = 13;

QColor comparePathColour(int index);
Qt::PenStyle comparePathStyle(int index);

// The entry's place in compareEntries() (its colour's index); -1 for an entry not among them.
int compareEntryIndex(const CompareEntry& entry);

}  // namespace bd
