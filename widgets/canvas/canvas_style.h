// SPDX-License-Identifier: MIT
// The map canvas' sizes and colours that more than one of its files uses (private to canvas/).
#pragma once

#include <QColor>

namespace bd::canvas_style {

inline constexpr double kMarkerRadius = 8.0;  // screen pixels
inline const QColor kPixelGridColour(0, 0, 0, 28);
inline const QColor kBlockGridColour(40, 90, 200, 110);

}  // namespace bd::canvas_style
