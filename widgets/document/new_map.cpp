// SPDX-License-Identifier: MIT
#include "widgets/document/new_map.h"

#include <QCoreApplication>
#include <QLocale>

namespace bd {

NewMap::NewMap(MapDocument* document, int width, int height, double resolution)
    : ReplaceMap(document, OccupancyGrid(width, height, resolution),
                 {0.1 * width + 0.5, 0.9 * height - 0.5}, {0.9 * width - 0.5, 0.1 * height + 0.5}) {
  setTextFn([width, height] {
    // In the locale's digits (Arabic-Indic in Arabic), without group separators.
    QLocale locale;
    locale.setNumberOptions(locale.numberOptions() | QLocale::OmitGroupSeparator);
    return QCoreApplication::translate("Undo Commands", "New Map %1 x %2")
        .arg(locale.toString(width), locale.toString(height));
  });
}

}  // namespace bd
