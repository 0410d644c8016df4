// SPDX-License-Identifier: MIT
#include "widgets/document/resize_map.h"

#include <QCoreApplication>
#include <QLocale>
#include <algorithm>

#include "widgets/common/text_numbers.h"

namespace bd {

namespace {

OccupancyGrid resized(const OccupancyGrid& old, int width, int height) {
  OccupancyGrid map(width, height, old.resolution(), old.origin());
  map.setDatum(old.datum());  // the world frame does not move: the kept cells stay where they were
  for (int r = 0; r < std::min(height, old.height()); ++r)
    for (int c = 0; c < std::min(width, old.width()); ++c)
      map.setState(c, r, old.state(c, r));
  return map;
}

}  // namespace

ResizeMap::ResizeMap(MapDocument* document, int width, int height)
    : ReplaceMap(document, resized(document->map(), width, height),
                 clampToMap(OccupancyGrid(width, height), document->start()),
                 clampToMap(OccupancyGrid(width, height), document->goal())) {
  setTextFn([width, height] {
    return QCoreApplication::translate("Undo Commands", "Resize Map to %1 x %2")
        .arg(textNumber(width), textNumber(height));
  });
}

}  // namespace bd
