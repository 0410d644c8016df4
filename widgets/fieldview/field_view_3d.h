// SPDX-License-Identifier: MIT
// The potential as a 3-D surface (Qt Data Visualization), sampled at the view's own resolution:
// the raw pixel field, the block averages before the fill, or the filled block values at the
// current trace step. A slider clamps the heights (the Gaussian bumps on the obstacles dwarf the
// bowl), the steepest block descent from the start rides on the surface as a line of beads, the
// planned path as another, and the start and goal are marked as in every view. Without an OpenGL
// context (offscreen, minimal, no driver) the view shows a label instead.
#pragma once

#include <QImage>
#include <QVector3D>
#include <QWidget>
#include <vector>

#include "widgets/fieldview/field_scale.h"
#include "widgets/fieldview/fill_scene.h"
#include "widgets/common/retranslator.h"
#include "widgets/marker_style.h"

class Q3DSurface;
class QSurface3DSeries;
class QComboBox;
class QLabel;
class QSlider;
class QStackedLayout;
class QWindow;

namespace bd {

// Which field the surface shows.
enum class SurfaceField {
  Raw,            // the potential at every (sampled) pixel
  BlockAverages,  // each pixel its block's mean before the fill
  Filled,         // each pixel its block's value at the current fill step
};

class FieldView3D : public QWidget {
  Q_OBJECT

 public:
  explicit FieldView3D(QWidget* parent = nullptr);

  // Whether this process can make an OpenGL context current (tried once: a QOpenGLContext on a
  // QOffscreenSurface), not a guess from the platform's name.
  static bool platformSupports3D();
  bool hasGraph() const { return m_graph != nullptr; }
  // Creates the graph now (if OpenGL works) instead of at the first show.
  bool ensureGraph();
  // The surface's window (null without a graph).
  QWindow* surfaceWindow() const;

  void setScene(const FillScene& scene);
  void setField(SurfaceField field);
  SurfaceField field() const { return m_field; }
  // BeforeFill shows the raw field, AfterFill the filled values (the stepper's switch).
  void setStage(FieldStage stage);
  FieldStage stage() const;
  void setScale(FieldScale scale);
  FieldScale scale() const { return m_scale; }
  // The heights are clamped at lower + clamp * (upper - lower) of the scale's range, 0 < clamp
  // <= 1.
  void setHeightClamp(double clamp);
  double heightClamp() const { return m_clamp; }
  void setStepValues(const std::vector<double>& values);
  // Whether the planned path rides on the surface (the Fill dock: at its last step only).
  void setPathVisible(bool visible);
  bool pathVisible() const { return m_pathVisible; }

  // The samples (cols x rows) and the height drawn at sample (i, j) (the series' data), after the
  // scale and the clamp; for tests and the dev renderer.
  int sampleCols() const { return m_samples.cols; }
  int sampleRows() const { return m_samples.rows; }
  const SampleGrid& samples() const { return m_samples; }
  float heightAt(int i, int j) const;
  // The value of the shown field at sample (i, j) before scale and clamp.
  double valueAt(int i, int j) const { return m_values(i, j); }
  // The descent's blocks (the steepest descent from the start's block over the shown block
  // values) and the points of its line on the surface (x, height, y), and the path's points.
  const std::vector<int>& descent() const { return m_descent; }
  const std::vector<QVector3D>& descentLine() const { return m_descentLine; }
  const std::vector<QVector3D>& pathLine() const { return m_pathLine; }
  // Where the S and G letters float (x, height, y): above the surface's highest point.
  const std::vector<QVector3D>& markerLabels() const { return m_markerLabels; }
  // The colour the start and goal markers are drawn in.
  QColor markerColour(markers::Marker kind) const;
  // Renders the graph to an image (null when there is no graph).
  QImage renderImage(QSize size);
  // The view as on screen, its controls and the rendered surface (a window container's
  // contents are not in QWidget::grab).
  QImage grabView();
  // Writes the rendered surface to `file`: PNG, or SVG / PDF holding it as an image (a 3-D
  // rendering has no vectors); the problem, or empty on success (no OpenGL: a problem).
  QString exportFigure(const QString& file);

 protected:
  void showEvent(QShowEvent* event) override;
  // The surface's window takes the keyboard focus when clicked: its keys are handed to this
  // widget, so they reach the panel around it (the Fill dock's stepper keys).
  bool eventFilter(QObject* watched, QEvent* event) override;
  void changeEvent(QEvent* event) override;

 private:
  Retranslator m_texts;  // the texts that follow the language
  void rebuild();
  void rebuildItems(const ValueRange& range);
  float surfaceHeight(double value, const ValueRange& range) const;
  float heightUnder(Point2 p) const;
  void retitle();

  FillScene m_scene;
  SurfaceField m_field = SurfaceField::Raw;
  FieldScale m_scale = FieldScale::Clipped;
  double m_clamp = 1.0;
  bool m_pathVisible = true;
  std::vector<double> m_stepValues;
  SampleGrid m_samples;
  Grid2D<double> m_values;  // the shown field at the samples
  ValueRange m_range;
  std::vector<int> m_descent;
  std::vector<QVector3D> m_descentLine;
  std::vector<QVector3D> m_pathLine;
  std::vector<QVector3D> m_markerLabels;  // the start's, then the goal's

  QComboBox* m_fieldBox = nullptr;
  QComboBox* m_scaleBox = nullptr;
  QSlider* m_clampSlider = nullptr;
  QLabel* m_clampLabel = nullptr;
  QStackedLayout* m_stack = nullptr;
  QLabel* m_placeholder = nullptr;
  Q3DSurface* m_graph = nullptr;         // owned by its window container
  QSurface3DSeries* m_series = nullptr;  // the data, kept without a graph too (tests)
};

}  // namespace bd
