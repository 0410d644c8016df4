// SPDX-License-Identifier: MIT
// The colours the field views share, so the 2-D map, the 3-D surface and the block figure agree.
#pragma once

#include <QColor>
#include <utility>
#include <vector>

#include "widgets/marker_style.h"

namespace bd::palette {

// Viridis-like stops (position 0..1, colour): dark blue bowl at the goal, yellow ridges, as the
// paper's field figures show it.
inline std::vector<std::pair<double, QColor>> fieldStops() {
  return {{0.00, QColor(0x44, 0x01, 0x54)},
          {0.25, QColor(0x3b, 0x52, 0x8b)},
          {0.50, QColor(0x21, 0x91, 0x8c)},
          {0.75, QColor(0x5e, 0xc9, 0x62)},
          {1.00, QColor(0xfd, 0xe7, 0x25)}};
}

inline QColor obstacle() {
  return QColor(0x26, 0x26, 0x26);
}
inline QColor blockGrid() {
  return QColor(255, 255, 255, 110);
}
inline QColor raised() {
  return QColor(0xe0, 0x1e, 0x8c);
}  // magenta: raised at this step
inline QColor neighbour() {
  return QColor(0xf5, 0x9e, 0x0b);
}  // amber: its neighbours
inline QColor minimum() {
  return QColor(0xd6, 0x27, 0x28);
}  // red: a local minimum
// The start and goal markers are every view's (widgets/marker_style.h).
inline QColor goal() {
  return markers::goalColour();
}
inline QColor start() {
  return markers::startColour();
}
inline QColor reached() {
  return QColor(0x1a, 0x9e, 0x3a);
}  // green: the descent reaches the goal's block
inline QColor selected() {
  return QColor(0x0e, 0x74, 0x90);
}  // teal: the block clicked and its neighbours
inline QColor idText() {
  return QColor(0x1f, 0x4e, 0xd8);
}  // block ids in blue
inline QColor valueText() {
  return QColor(0xc6, 0x1a, 0x1a);
}  // block values in red
inline QColor impassable() {
  return QColor(0xa3, 0xa3, 0xa3);
}

}  // namespace bd::palette
