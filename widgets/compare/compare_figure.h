// SPDX-License-Identifier: MIT
// The comparison as one figure: the map with every planner's path and the legend (the canvas'
// own rendering) on the left, the bar chart on the right; PNG, SVG or PDF by the file's extension
// (widgets/export/figure_export.h: atomic, a failure leaves the old file).
#pragma once

#include <QSize>
#include <QString>

namespace bd {

class CompareChart;
class MapCanvas;

inline constexpr QSize kCompareFigureSize{1500, 640};

// Empty on success, else the problem (translated).
QString exportCompareFigure(const MapCanvas& canvas, const CompareChart& chart, const QString& file,
                            QSize size = kCompareFigureSize);

}  // namespace bd
