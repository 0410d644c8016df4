// SPDX-License-Identifier: MIT
#include "widgets/document/clear_map.h"

#include <QCoreApplication>
#include <algorithm>

namespace bd {

namespace {

// The same map (size, resolution, origin, datum) with every cell free.
OccupancyGrid cleared(OccupancyGrid map) {
  std::fill(map.cells().data().begin(), map.cells().data().end(), CellState::Free);
  return map;
}

}  // namespace

ClearMap::ClearMap(MapDocument* document)
    : ReplaceMap(document, cleared(document->map()), document->start(), document->goal()) {
  setTextFn([] { return QCoreApplication::translate("Undo Commands", "Clear Map"); });
}

}  // namespace bd
