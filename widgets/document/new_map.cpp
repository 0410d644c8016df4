// SPDX-License-Identifier: MIT
#include "widgets/document/new_map.h"

#include <QCoreApplication>
#include <QLocale>

#include "widgets/common/text_numbers.h"

namespace bd {

NewMap::NewMap(MapDocument* document, int width, int height, double resolution)
    : ReplaceMap(document, OccupancyGrid(width, height, resolution),
                 {0.1 * width + 0.5, 0.9 * height - 0.5}, {0.9 * width - 0.5, 0.1 * height + 0.5}) {
  setTextFn([width, height] {
    return QCoreApplication::translate("Undo Commands", "New Map %1 x %2")
        .arg(textNumber(width), textNumber(height));
  });
}

}  // namespace bd
