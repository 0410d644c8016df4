// SPDX-License-Identifier: MIT
// The Tracking panel's widgets and plot items (private to tracking/): the one place besides the
// panel's .cpp files that names the plotting library (QCustomPlot).
#pragma once

#include <qcustomplot.h>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QTabWidget>
#include <functional>

#include "widgets/tracking/tracking_panel.h"

namespace bd {

using TextFn = std::function<QString()>;  // a text in the language of the moment

struct TrackingPanel::Ui {
  QComboBox* profile = nullptr;
  QDoubleSpinBox* speed = nullptr;
  QDoubleSpinBox* k1 = nullptr;
  QDoubleSpinBox* k2 = nullptr;
  QDoubleSpinBox* k3 = nullptr;
  QDoubleSpinBox* offsetX = nullptr;
  QDoubleSpinBox* offsetY = nullptr;
  QDoubleSpinBox* offsetTheta = nullptr;
  QDoubleSpinBox* noise = nullptr;
  QSpinBox* seed = nullptr;
  QPushButton* runButton = nullptr;
  QPushButton* exportPlots = nullptr;
  QPushButton* exportLog = nullptr;
  QLabel* summary = nullptr;
  QTabWidget* tabs = nullptr;

  QCustomPlot* tracking = nullptr;  // the paper's figure: 3 x 2
  QCustomPlot* commands = nullptr;  // v and w with their limits
  QCustomPlot* trajectory = nullptr;

  QCPGraph* stateRef[3] = {};
  QCPGraph* stateActual[3] = {};
  QCPGraph* stateError[3] = {};
  QCPGraph* v = nullptr;
  QCPGraph* vd = nullptr;
  QCPGraph* vLimits[2] = {};
  QCPGraph* w = nullptr;
  QCPGraph* wd = nullptr;
  QCPGraph* wLimits[2] = {};
  QCPColorMap* map = nullptr;
  QCPCurve* refCurve = nullptr;
  QCPCurve* drivenCurve = nullptr;
  QCPCurve* liveCurve = nullptr;

  QCustomPlot* figure(Figure f) const {
    switch (f) {
      case Figure::Tracking:
        return tracking;
      case Figure::Commands:
        return commands;
      case Figure::Trajectory:
        return trajectory;
    }
    return tracking;
  }
};

}  // namespace bd
