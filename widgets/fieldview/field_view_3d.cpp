// SPDX-License-Identifier: MIT
#include "widgets/fieldview/field_view_3d.h"

#include <QComboBox>
#include <QEvent>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QStackedLayout>
#include <QVBoxLayout>
#include <QtDataVisualization/Q3DSurface>
#include <QtDataVisualization/QSurface3DSeries>
#include <QtDataVisualization/QSurfaceDataProxy>
#include <QtDataVisualization/QValue3DAxis>
#include <algorithm>
#include <cmath>

#include "widgets/fieldview/field_palette.h"

namespace bd {

namespace {

// More samples than this per side make llvmpipe sluggish and add nothing a viewer can see.
constexpr int kMaxSamples = 160;

}  // namespace

FieldView3D::FieldView3D(QWidget* parent) : QWidget(parent) {
  m_stageBox = new QComboBox(this);
  m_stageBox->addItems({QString(), QString()});
  m_scaleBox = new QComboBox(this);
  m_scaleBox->addItems({QString(), QString(), QString()});
  m_scaleBox->setCurrentIndex(static_cast<int>(m_scale));
  auto* controls = new QHBoxLayout;
  controls->addWidget(m_stageBox);
  controls->addWidget(m_scaleBox);
  controls->addStretch(1);

  m_placeholder = new QLabel(this);
  m_placeholder->setAlignment(Qt::AlignCenter);
  m_placeholder->setWordWrap(true);
  m_texts.bind([this] {
    m_stageBox->setItemText(0, tr("Before fill"));
    m_stageBox->setItemText(1, tr("After fill (blocks)"));
    m_scaleBox->setItemText(0, tr("Linear"));
    m_scaleBox->setItemText(1, tr("Clipped (95 %)"));
    m_scaleBox->setItemText(2, tr("Logarithmic"));
    m_placeholder->setText(platformSupports3D()
                               ? tr("The 3-D view appears when this panel is shown.")
                               : tr("The 3-D view needs an OpenGL window; the \"%1\" platform "
                                    "has none. The 2-D view shows the same field.")
                                     .arg(QGuiApplication::platformName()));
    if (m_graph) {
      m_graph->axisX()->setTitle(tr("x (px)"));
      m_graph->axisZ()->setTitle(tr("y (px)"));
    }
  });
  m_stack = new QStackedLayout;
  m_stack->addWidget(m_placeholder);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addLayout(controls);
  layout->addLayout(m_stack, 1);

  connect(m_stageBox, &QComboBox::currentIndexChanged, this,
          [this](int i) { setStage(static_cast<FieldStage>(i)); });
  connect(m_scaleBox, &QComboBox::currentIndexChanged, this,
          [this](int i) { setScale(static_cast<FieldScale>(i)); });
}

bool FieldView3D::platformSupports3D() {
  const QString platform = QGuiApplication::platformName();
  return platform != QLatin1String("offscreen") && platform != QLatin1String("minimal");
}

bool FieldView3D::ensureGraph() {
  if (m_graph)
    return true;
  if (!platformSupports3D())
    return false;
  m_graph = new Q3DSurface;
  m_graph->activeTheme()->setType(Q3DTheme::ThemeQt);
  QFont labels = m_graph->activeTheme()->font();
  labels.setPointSize(48);  // label textures are scaled down with the scene: large is readable
  m_graph->activeTheme()->setFont(labels);
  m_graph->setShadowQuality(QAbstract3DGraph::ShadowQualityNone);
  m_graph->scene()->activeCamera()->setCameraPreset(Q3DCamera::CameraPresetIsometricRightHigh);
  m_graph->axisX()->setTitle(tr("x (px)"));
  m_graph->axisZ()->setTitle(tr("y (px)"));
  m_graph->axisZ()->setReversed(true);  // y down, as on the map
  for (QValue3DAxis* axis : {m_graph->axisX(), m_graph->axisY(), m_graph->axisZ()}) {
    axis->setTitleVisible(true);
    axis->setLabelFormat(QStringLiteral("%.0f"));
  }
  m_series = new QSurface3DSeries;
  m_series->setDrawMode(QSurface3DSeries::DrawSurface);
  m_series->setFlatShadingEnabled(false);
  QLinearGradient gradient;
  for (const auto& [at, colour] : palette::fieldStops())
    gradient.setColorAt(at, colour);
  m_series->setBaseGradient(gradient);
  m_series->setColorStyle(Q3DTheme::ColorStyleRangeGradient);
  m_graph->addSeries(m_series);
  QWidget* container = QWidget::createWindowContainer(m_graph, this);
  container->setMinimumSize(240, 200);
  container->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  m_stack->addWidget(container);
  m_stack->setCurrentWidget(container);
  rebuild();
  return true;
}

void FieldView3D::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  ensureGraph();
}

void FieldView3D::setScene(const FillScene& scene) {
  m_scene = scene;
  m_stepValues = scene.fill.values.empty() ? scene.blockValues : scene.fill.values;
  rebuild();
}

void FieldView3D::setStage(FieldStage stage) {
  if (stage == m_stage)
    return;
  m_stage = stage;
  m_stageBox->setCurrentIndex(static_cast<int>(stage));
  rebuild();
}

void FieldView3D::setScale(FieldScale scale) {
  if (scale == m_scale)
    return;
  m_scale = scale;
  m_scaleBox->setCurrentIndex(static_cast<int>(scale));
  rebuild();
}

void FieldView3D::setStepValues(const std::vector<double>& values) {
  m_stepValues = values;
  if (m_stage == FieldStage::AfterFill)
    rebuild();
}

QImage FieldView3D::renderImage(QSize size) {
  if (!ensureGraph())
    return {};
  return m_graph->renderToImage(4, size);
}

void FieldView3D::rebuild() {
  const bool after = m_stage == FieldStage::AfterFill && m_scene.blocks.count() > 0 &&
                     m_stepValues.size() >= static_cast<std::size_t>(m_scene.blocks.nodeCount());
  const Grid2D<double> field =
      after ? blockValueField(m_scene.blocks, m_stepValues) : m_scene.field;
  const int w = field.width();
  const int h = field.height();
  const int stride = std::max(1, (std::max(w, h) + kMaxSamples - 1) / kMaxSamples);
  m_sampleCols = w > 0 ? (w + stride - 1) / stride : 0;
  m_sampleRows = h > 0 ? (h + stride - 1) / stride : 0;
  if (!m_graph || w == 0 || h == 0)
    return;

  // Colours stay put while stepping: after the fill, the range is that of the final values.
  const Grid2D<double>& rangeField = after && !m_scene.fill.values.empty()
                                         ? blockValueField(m_scene.blocks, m_scene.fill.values)
                                         : field;
  const ValueRange range = colourRange(rangeField, m_scene.obstacles, m_scale);
  const bool log = m_scale == FieldScale::Logarithmic;
  auto height = [&](double v) {
    v = std::clamp(v, range.lower, range.upper);
    return static_cast<float>(log ? std::log10(v) : v);
  };

  auto* rows = new QSurfaceDataArray;
  rows->reserve(m_sampleRows);
  for (int r = 0; r < h; r += stride) {
    auto* row = new QSurfaceDataRow(m_sampleCols);
    int i = 0;
    for (int c = 0; c < w; c += stride) {
      (*row)[i++].setPosition(QVector3D(c + 0.5f, height(field(c, r)), r + 0.5f));
    }
    rows->append(row);
  }
  m_series->dataProxy()->resetArray(rows);
  m_graph->axisX()->setRange(0, w);
  m_graph->axisZ()->setRange(0, h);
  m_graph->axisY()->setRange(height(range.lower), height(range.upper));
  m_graph->axisY()->setTitle(log ? tr("log10 value")
                                 : (after ? tr("block value") : tr("potential")));
  m_graph->axisY()->setLabelFormat(log ? QStringLiteral("%.1f") : QStringLiteral("%.0f"));
  m_graph->setHorizontalAspectRatio(static_cast<float>(w) / static_cast<float>(h));
}

void FieldView3D::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) {
    m_texts.retranslate();
    if (m_graph && m_scene.field.width() > 0)
      rebuild();  // the value axis's title
  }
  QWidget::changeEvent(event);
}

}  // namespace bd
