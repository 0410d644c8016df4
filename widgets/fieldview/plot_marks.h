// SPDX-License-Identifier: MIT
// Small QCustomPlot pieces the field views share (include after qcustomplot.h).
#pragma once

#include "qcustomplot.h"

namespace bd {

// A graph of marks only (no line, not selectable), drawn with `style`.
inline QCPGraph* markerGraph(QCustomPlot* plot, const QCPScatterStyle& style) {
  QCPGraph* g = plot->addGraph();
  g->setLineStyle(QCPGraph::lsNone);
  g->setScatterStyle(style);
  g->setSelectable(QCP::stNone);
  return g;
}

}  // namespace bd
