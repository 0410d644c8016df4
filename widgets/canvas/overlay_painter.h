// SPDX-License-Identifier: MIT
// How the canvas draws its overlay paths: the lines and trap crosses in map coordinates, and the
// legend in widget (or export) coordinates, so the screen and the PNG/SVG/PDF export share them.
#pragma once

#include <QRectF>

#include "widgets/canvas/overlay_path.h"

class QPainter;

namespace bd {

// `painter` maps map pixels; `scale` is output pixels per map pixel (for cosmetic widths).
void paintOverlayPaths(QPainter& painter, const OverlayPaths& paths, double scale);
// A box in the bottom-left corner of `area`: a short line in each path's colour and style, its
// label.
void paintOverlayLegend(QPainter& painter, const OverlayPaths& paths, const QRectF& area);

}  // namespace bd
