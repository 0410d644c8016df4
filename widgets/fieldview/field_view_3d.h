// SPDX-License-Identifier: MIT
// The potential field as a 3-D surface (Qt Data Visualization): before the fill, or the block
// values at the current trace step, heights clipped or logarithmic as in the 2-D view.
// Q3DSurface needs OpenGL and crashes under the offscreen platform, so the graph is created lazily
// when the view is first shown on a real platform (xcb, wayland, ...); otherwise a label says why.
#pragma once

#include <QImage>
#include <QWidget>
#include <vector>

#include "widgets/fieldview/field_scale.h"
#include "widgets/fieldview/fill_scene.h"
#include "widgets/mainwindow/retranslator.h"

class Q3DSurface;
class QSurface3DSeries;
class QComboBox;
class QLabel;
class QStackedLayout;

namespace bd {

class FieldView3D : public QWidget {
  Q_OBJECT

 public:
  explicit FieldView3D(QWidget* parent = nullptr);

  // False on platforms without OpenGL windows (offscreen, minimal): the view shows a label.
  static bool platformSupports3D();
  bool hasGraph() const { return m_graph != nullptr; }
  // Creates the graph now (if the platform supports it) instead of at the first show.
  bool ensureGraph();

  void setScene(const FillScene& scene);
  void setStage(FieldStage stage);
  FieldStage stage() const { return m_stage; }
  void setScale(FieldScale scale);
  FieldScale scale() const { return m_scale; }
  void setStepValues(const std::vector<double>& values);

  // The heights shown, (rows x cols) after downsampling; for tests and the dev renderer.
  int sampleCols() const { return m_sampleCols; }
  int sampleRows() const { return m_sampleRows; }
  // Renders the graph to an image (null when there is no graph).
  QImage renderImage(QSize size);

 protected:
  void showEvent(QShowEvent* event) override;

 protected:
  void changeEvent(QEvent* event) override;

 private:
  Retranslator m_texts;  // the texts that follow the language
  void rebuild();

  FillScene m_scene;
  FieldStage m_stage = FieldStage::BeforeFill;
  FieldScale m_scale = FieldScale::Clipped;
  std::vector<double> m_stepValues;
  int m_sampleCols = 0;
  int m_sampleRows = 0;

  QComboBox* m_stageBox = nullptr;
  QComboBox* m_scaleBox = nullptr;
  QStackedLayout* m_stack = nullptr;
  QLabel* m_placeholder = nullptr;
  Q3DSurface* m_graph = nullptr;  // owned by its window container
  QSurface3DSeries* m_series = nullptr;
};

}  // namespace bd
