// SPDX-License-Identifier: MIT
#include "widgets/compare/compare_palette.h"

#include <array>

#include "widgets/compare/compare_entry.h"

namespace bd {

namespace {

// In compareEntries()' order: bulldozer-gwo, -pso, -ga, -abc, -exact, apf, adaptive-apf, fluid,
// astar, prm, rrt, rrt-connect, rrt-star.
const std::array<QColor, kComparePaletteSize> kPalette = {
    QColor(0x00, 0x72, 0xB2),  // GWO: blue (Okabe-Ito)
    QColor(0x8C, 0x56, 0x4B),  // PSO: brown (Tableau)
    QColor(0x94, 0x67, 0xBD),  // GA: purple (Tableau)
    QColor(0xBC, 0xBD, 0x22),  // ABC: olive (Tableau)
    QColor(0xE4, 0x1A, 0x1C),  // exact: red
    QColor(0xD5, 0x5E, 0x00),  // APF: vermillion (Okabe-Ito)
    QColor(0x00, 0x9E, 0x73),  // adaptive APF: bluish green (Okabe-Ito)
    QColor(0xCC, 0x79, 0xA7),  // fluid: reddish purple (Okabe-Ito)
    QColor(0xE6, 0x9F, 0x00),  // A*: orange (Okabe-Ito)
    QColor(0x56, 0xB4, 0xE9),  // PRM: sky blue (Okabe-Ito)
    QColor(0x2C, 0xA0, 0x2C),  // RRT: green (Tableau)
    QColor(0x00, 0x00, 0x00),  // RRT-Connect: black (Okabe-Ito)
    QColor(0x1F, 0x3A, 0x93),  // RRT*: navy
};

}  // namespace

QColor comparePathColour(int index) {
  const int n = static_cast<int>(kPalette.size());
  return kPalette[static_cast<std::size_t>(((index % n) + n) % n)];
}

Qt::PenStyle comparePathStyle(int index) {
  const int round = index / static_cast<int>(kPalette.size());
  return round <= 0 ? Qt::SolidLine : round == 1 ? Qt::DashLine : Qt::DotLine;
}

int compareEntryIndex(const CompareEntry& entry) {
  const auto& entries = compareEntries();
  for (std::size_t i = 0; i < entries.size(); ++i)
    if (entries[i].id == entry.id)
      return static_cast<int>(i);
  return -1;
}

}  // namespace bd
