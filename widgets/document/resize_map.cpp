// SPDX-License-Identifier: MIT
#include "widgets/document/resize_map.h"

#include <QCoreApplication>
#include <QLocale>
#include <algorithm>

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
    // In the locale's digits (Arabic-Indic in Arabic), without group separators.
    QLocale locale;
    locale.setNumberOptions(locale.numberOptions() | QLocale::OmitGroupSeparator);
    return QCoreApplication::translate("Undo Commands", "Resize Map to %1 x %2")
        .arg(locale.toString(width), locale.toString(height));
  });
}

}  // namespace bd
