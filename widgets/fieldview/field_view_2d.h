// SPDX-License-Identifier: MIT
// The potential field as a heat map with a colour bar: before the fill (the pixel field) or after
// it (the block values at the current trace step), obstacles in dark grey, the block grid, the
// goal and start, and the block raised at the current step with its neighbours outlined.
// The plotting library stays behind this header (pimpl), so swapping it touches one file.
#pragma once

#include <QImage>
#include <QWidget>
#include <memory>
#include <vector>

#include "widgets/fieldview/field_scale.h"
#include "widgets/fieldview/fill_scene.h"
#include "widgets/common/retranslator.h"
#include "widgets/marker_style.h"

namespace bd {

class FieldView2D : public QWidget {
  Q_OBJECT

 public:
  explicit FieldView2D(QWidget* parent = nullptr);
  ~FieldView2D() override;

  void setScene(const FillScene& scene);
  const FillScene& scene() const;

  void setStage(FieldStage stage);
  FieldStage stage() const;
  void setScale(FieldScale scale);
  FieldScale scale() const;
  void setBlockGridVisible(bool visible);
  bool blockGridVisible() const;

  // The block values at the current trace step, the block raised at it (0 = none) and the
  // neighbours to outline. Shown in the AfterFill stage.
  void setStepValues(const std::vector<double>& values, int raisedBlock,
                     const std::vector<int>& neighbours);

  // The steepest block descent from the start's block over the values shown (the unfilled
  // blocks before the fill, the step's values after it), ending in a red cross where trapped.
  const std::vector<int>& descent() const;

  // The colour range in use (after the scale's clipping).
  ValueRange colourRange() const;
  // The value of the current stage's field at pixel point p (exact, not the sample drawn there),
  // NaN outside the map.
  double shownValue(double x, double y) const;
  // The samples drawn (the view's own resolution, at most about its size in device pixels).
  QSize sampleSize() const;
  // Whether the planned path is drawn (the Fill dock draws it at its last step only: before the
  // fill there is no path yet).
  void setPathVisible(bool visible);
  bool pathVisible() const;
  // The path drawn (map pixels; empty while hidden) and the colour a marker is drawn in.
  QVector<QPointF> drawnPath() const;
  QColor markerColour(markers::Marker kind) const;
  // The axes' ranges, x and y (map pixels): the whole map, 0..width x 0..height, once laid out.
  QRectF axisRanges() const;
  // Where map pixel point (x, y) is drawn, in the coordinates of renderPlot()'s last image.
  QPointF plotPosition(double x, double y) const;
  // Writes the plot to `file` (PNG, SVG or PDF by extension; SVG and PDF keep the axes and
  // markers as vectors); the problem, or empty on success.
  QString exportFigure(const QString& file);
  // The plot alone, rendered at `size` (for screenshots and tests).
  QImage renderPlot(QSize size) const;

 signals:
  void stageChanged(bd::FieldStage stage);
  // The cursor is over pixel point (x, y) where the shown field is `value`.
  void hovered(double x, double y, double value);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  Retranslator m_texts;  // the texts that follow the language
  struct Impl;
  std::unique_ptr<Impl> m_impl;
  void rebuild();
  bool showsBlockValues() const;
  void updateHighlight();
  void updateDescent();
  void fitAxes();
  void resizeEvent(QResizeEvent* event) override;
};

}  // namespace bd
