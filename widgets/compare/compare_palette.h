// SPDX-License-Identifier: MIT
// The Compare dock's colours: Okabe and Ito's colour-blind-safe palette (Okabe & Ito 2008, "Color
// Universal Design"), the yellow last because it is faint on the white map; past eight paths the
// colours repeat dashed, then dotted.
#pragma once

#include <QColor>

namespace bd {

QColor comparePathColour(int index);
Qt::PenStyle comparePathStyle(int index);

}  // namespace bd
