// SPDX-License-Identifier: MIT
// The comparison's bar chart: path length (px) and planning time (ms, logarithmic: the planners
// span four orders of magnitude) side by side, one bar per planner in its path's colour; the time
// bar is the median of the timed runs, a whisker spans their fastest and slowest; greyed when
// stale. QCustomPlot stays inside the .cpp.
#pragma once

#include <QColor>
#include <QString>
#include <QWidget>
#include <optional>
#include <vector>

#include "widgets/compare/compare_row.h"

class QCustomPlot;
class QPainter;

namespace bd {

class CompareChart : public QWidget {
  Q_OBJECT

 public:
  explicit CompareChart(QWidget* parent = nullptr);

  void setRows(const std::vector<CompareRow>& rows);
  // Issue #26: bars of a comparison that no longer belongs to the map, greyed as its paths are
  // (until setStale(false)).
  void setStale(bool stale);

  // What the chart shows, read back from its bars (for tests): per planner, its tick label, its
  // colour, the length bar (none for a failed plan) and the time bar.
  struct Bar {
    QString label;
    QColor colour;
    std::optional<double> lengthPx;
    double timeMs = 0.0;  // 0: no bar (the planner reported no time)
  };
  std::vector<Bar> bars() const;

  // Paints the chart into `target` as vectors (QCustomPlot's own painter, recorded in a QPicture),
  // for the PNG/SVG/PDF figure.
  void paint(QPainter& painter, const QRectF& target) const;

  QSize sizeHint() const override { return {520, 300}; }

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void rebuild();
  // As many length ticks as the length column has room for (issue #26: its labels collided).
  void fitLengthTicks();

  QCustomPlot* m_plot = nullptr;
  std::vector<CompareRow> m_rows;
  bool m_stale = false;
};

}  // namespace bd
