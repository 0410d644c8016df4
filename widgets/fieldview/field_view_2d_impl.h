// SPDX-License-Identifier: MIT
// FieldView2D's state and plot items (private to fieldview/), shared by field_view_2d.cpp (the
// controls, the scene, the read-out) and field_view_2d_drawing.cpp (the field, grid, highlight and
// axes drawn into the plot).
#pragma once

#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <algorithm>
#include <cmath>
#include <vector>

#include "qcustomplot.h"
#include "widgets/fieldview/field_view_2d.h"

namespace bd {

struct FieldView2D::Impl {
  FillScene scene;
  FieldStage stage = FieldStage::BeforeFill;
  FieldScale scale = FieldScale::Clipped;
  bool gridVisible = true;
  std::vector<double> stepValues;
  int raisedBlock = 0;
  std::vector<int> neighbours;
  SampleGrid samples;         // where the field is sampled (the view's own resolution)
  Grid2D<double> shown;       // the field currently drawn, at the samples
  Grid2D<std::uint8_t> mask;  // the obstacles at the samples
  ValueRange range;

  QComboBox* stageBox = nullptr;
  QComboBox* scaleBox = nullptr;
  QCheckBox* gridBox = nullptr;
  QLabel* readout = nullptr;
  QCustomPlot* plot = nullptr;
  QCPColorMap* map = nullptr;
  QCPColorScale* colourScale = nullptr;
  QCPGraph* goal = nullptr;
  QCPGraph* start = nullptr;
  QCPItemText* goalLetter = nullptr;
  QCPItemText* startLetter = nullptr;
  QCPCurve* pathCasing = nullptr;  // white under the path, so it reads on every colour
  QCPCurve* path = nullptr;
  std::vector<QCPItemLine*> gridLines;
  std::vector<QCPItemRect*> highlight;
  QCPCurve* descent = nullptr;
  QCPGraph* trapMark = nullptr;
  std::vector<int> descentBlocks;
  QSize fittedArea;  // the axis rect size the ranges were last fitted to

  // Samples per side for a plot area of `area` device pixels: one per pixel, within bounds.
  static int samplesFor(QSize area, double devicePixelRatio) {
    const double longer = std::max(area.width(), area.height()) * devicePixelRatio;
    return std::clamp(static_cast<int>(std::ceil(longer)), 256, 2048);
  }
};

}  // namespace bd
