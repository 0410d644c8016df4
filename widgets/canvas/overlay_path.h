// SPDX-License-Identifier: MIT
// Extra paths the canvas draws over the plan, each in its own colour and named in a legend (the
// Compare dock's planners), with a cross where a potential-field method got trapped. A stale one
// (planned on a map, start, goal or robot that has changed since) is drawn greyed and dashed, as
// the stale plan is, until it is planned again.
#pragma once

#include <QColor>
#include <QString>
#include <optional>
#include <vector>

#include "planner/core/geometry.h"

namespace bd {

struct OverlayPath {
  QString label;  // the legend's text, e.g. "APF: trapped"
  QColor colour;
  Qt::PenStyle style = Qt::SolidLine;
  Path path;                   // map pixels; may be empty (a planner that found none)
  std::optional<Point2> trap;  // Result::trap: drawn as a cross in the path's colour
  bool stale = false;
};

using OverlayPaths = std::vector<OverlayPath>;

}  // namespace bd
