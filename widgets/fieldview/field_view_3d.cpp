// SPDX-License-Identifier: MIT
#include "widgets/fieldview/field_view_3d.h"

#include <QComboBox>
#include <QEvent>
#include <QFile>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QPainter>
#include <QSlider>
#include <QStackedLayout>
#include <QVBoxLayout>
#include <QtDataVisualization/Q3DSurface>
#include <QtDataVisualization/QCustom3DItem>
#include <QtDataVisualization/QCustom3DLabel>
#include <QtDataVisualization/QSurface3DSeries>
#include <QtDataVisualization/QSurfaceDataProxy>
#include <QtDataVisualization/QValue3DAxis>
#include <QtDataVisualization/QValue3DAxisFormatter>
#include <algorithm>
#include <cmath>
#include <memory>

#include "widgets/export/figure_export.h"
#include "widgets/fieldview/field_palette.h"
#include "widgets/fieldview/view_export.h"
#include "widgets/marker_style.h"

namespace bd {

namespace {

// More samples than this per side make llvmpipe sluggish and add nothing a viewer can see.
constexpr int kMaxSamples = 160;
constexpr int kClampSteps = 100;     // the slider's resolution, in percent of the range
constexpr float kZoomLevel = 70.0f;  // percent of the preset's
// Qt Data Visualization's own sphere mesh (its resources), for the beads and markers.
const QString kSphereMesh = QStringLiteral(":/defaultMeshes/sphereSmooth");

QImage swatch(QColor colour) {
  QImage image(2, 2, QImage::Format_RGB32);
  image.fill(colour);
  return image;
}

// Points every `step` pixels along a polyline, its corners included.
std::vector<Point2> densify(const std::vector<Point2>& line, double step) {
  std::vector<Point2> out;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const Point2 a = line[i], b = line[i + 1];
    const int n = std::max(1, static_cast<int>(std::ceil(distance(a, b) / step)));
    for (int k = 0; k < n; ++k)
      out.push_back(a + (b - a) * (static_cast<double>(k) / n));
  }
  if (!line.empty())
    out.push_back(line.back());
  return out;
}

// 1, 2 or 5 times a power of ten, at least `span`.
double niceStep(double span) {
  if (!(span > 0.0))
    return 1.0;
  const double power = std::pow(10.0, std::floor(std::log10(span)));
  const double m = span / power;
  return (m <= 1.0 ? 1.0 : m <= 2.0 ? 2.0 : m <= 5.0 ? 5.0 : 10.0) * power;
}

// The height axis's labels without the one at its floor, where the x and y axes' first labels
// stand (#26: the "4" of the heights sat on the "0" of the map's axes).
class HeightFormatter : public QValue3DAxisFormatter {
 protected:
  QValue3DAxisFormatter* createNewInstance() const override { return new HeightFormatter; }
  QString stringForValue(qreal value, const QString& format) const override {
    const QValue3DAxis* a = axis();
    if (a && std::abs(value - a->min()) <= 1e-6 * std::max(1.0, double(a->max() - a->min())))
      return QString();
    return QValue3DAxisFormatter::stringForValue(value, format);
  }
};

}  // namespace

FieldView3D::FieldView3D(QWidget* parent) : QWidget(parent) {
  m_fieldBox = new QComboBox(this);
  m_fieldBox->addItems({QString(), QString(), QString()});
  m_scaleBox = new QComboBox(this);
  m_scaleBox->addItems({QString(), QString(), QString()});
  m_scaleBox->setCurrentIndex(static_cast<int>(m_scale));
  m_clampSlider = new QSlider(Qt::Horizontal, this);
  m_clampSlider->setRange(1, kClampSteps);
  m_clampSlider->setValue(kClampSteps);
  m_clampSlider->setMaximumWidth(160);
  m_clampSlider->setMinimumWidth(40);
  for (QComboBox* box : {m_fieldBox, m_scaleBox}) {  // the longest item does not hold it wide
    box->setMinimumWidth(box->fontMetrics().horizontalAdvance(QLatin1Char('x')) * 10);
  }
  m_clampLabel = new QLabel(this);
  auto* controls = new QHBoxLayout;
  controls->addWidget(m_fieldBox);
  controls->addWidget(m_scaleBox);
  controls->addWidget(m_clampLabel);
  controls->addWidget(m_clampSlider);
  controls->addStretch(1);

  m_placeholder = new QLabel(this);
  m_placeholder->setObjectName(QStringLiteral("placeholder"));
  m_placeholder->setAlignment(Qt::AlignCenter);
  m_placeholder->setWordWrap(true);
  m_texts.bind([this] {
    m_fieldBox->setItemText(0, tr("Raw potential"));
    m_fieldBox->setItemText(1, tr("Block averages"));
    m_fieldBox->setItemText(2, tr("Block values at this step"));
    m_fieldBox->setToolTip(
        tr("Raw: the potential at every pixel.\nBlock averages: each block's mean before the "
           "fill.\nBlock values at this step: the block values at the stepper's step, as the "
           "planner sees them."));
    m_scaleBox->setItemText(0, tr("Linear"));
    m_scaleBox->setItemText(1, tr("Clipped (95 %)"));
    m_scaleBox->setItemText(2, tr("Logarithmic"));
    m_clampSlider->setToolTip(
        tr("Clamp the heights: the bumps on the obstacles dwarf the bowl "
           "around the goal."));
    m_clampLabel->setText(
        tr("Clamp %1 %").arg(QLocale().toString(static_cast<int>(std::lround(m_clamp * 100)))));
    m_placeholder->setText(platformSupports3D()
                               ? tr("The 3-D view appears when this panel is shown.")
                               : tr("The 3-D view needs an OpenGL window; the \"%1\" platform "
                                    "has none. The 2-D view shows the same field.")
                                     .arg(QGuiApplication::platformName()));
    retitle();
  });
  m_stack = new QStackedLayout;
  m_stack->addWidget(m_placeholder);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addLayout(controls);
  layout->addLayout(m_stack, 1);

  // The data lives in the series even without a graph (no OpenGL): the tests read it there.
  m_series = new QSurface3DSeries;
  m_series->setParent(this);
  m_series->setDrawMode(QSurface3DSeries::DrawSurface);
  m_series->setFlatShadingEnabled(false);
  QLinearGradient gradient;
  for (const auto& [at, colour] : palette::fieldStops())
    gradient.setColorAt(at, colour);
  m_series->setBaseGradient(gradient);
  m_series->setColorStyle(Q3DTheme::ColorStyleRangeGradient);

  // The surface's window takes the right button (it turns the camera): the menu is on the
  // controls.
  installExportMenu(this, QStringLiteral("field-3d"),
                    [this](const QString& file) { return exportFigure(file); });
  connect(m_fieldBox, &QComboBox::currentIndexChanged, this,
          [this](int i) { setField(static_cast<SurfaceField>(i)); });
  connect(m_scaleBox, &QComboBox::currentIndexChanged, this,
          [this](int i) { setScale(static_cast<FieldScale>(i)); });
  connect(m_clampSlider, &QSlider::valueChanged, this,
          [this](int v) { setHeightClamp(static_cast<double>(v) / kClampSteps); });
}

bool FieldView3D::platformSupports3D() {
  // Q3DSurface crashes without a working OpenGL (offscreen, minimal, a broken driver): try one.
  static const bool works = [] {
    if (!QGuiApplication::instance())
      return false;
    QOpenGLContext context;
    if (!context.create())
      return false;
    QOffscreenSurface surface;
    surface.setFormat(context.format());
    surface.create();
    if (!surface.isValid() || !context.makeCurrent(&surface))
      return false;
    context.doneCurrent();
    return true;
  }();
  return works;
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
  // The preset's zoom puts the front axis labels outside a wide, short view (#26: cut off at
  // the bottom even at 1360 x 800): a little further away, everything is inside.
  m_graph->scene()->activeCamera()->setZoomLevel(kZoomLevel);
  // Looking at a point below the centre lifts the front corner, and its labels, into the view.
  m_graph->scene()->activeCamera()->setTarget(QVector3D(0.0f, -0.45f, 0.0f));
  m_graph->axisZ()->setReversed(true);  // y down, as on the map
  m_graph->axisY()->setFormatter(new HeightFormatter);
  for (QValue3DAxis* axis : {m_graph->axisX(), m_graph->axisY(), m_graph->axisZ()}) {
    axis->setTitleVisible(true);
    axis->setLabelFormat(QStringLiteral("%.0f"));
  }
  m_series->setParent(nullptr);
  m_graph->addSeries(m_series);  // the graph owns it from now on
  m_graph->installEventFilter(this);
  QWidget* container = QWidget::createWindowContainer(m_graph, this);
  container->setMinimumSize(160, 120);  // the dock's splitter moves freely (#26)
  container->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  container->setContextMenuPolicy(Qt::NoContextMenu);  // the view's own menu (exports)
  m_stack->addWidget(container);
  m_stack->setCurrentWidget(container);
  rebuild();
  return true;
}

QWindow* FieldView3D::surfaceWindow() const {
  return m_graph;
}

bool FieldView3D::eventFilter(QObject* watched, QEvent* event) {
  if (watched == m_graph && (event->type() == QEvent::KeyPress)) {
    // Sent to this widget, an ignored key goes on to the parents (QApplication::notify).
    const std::unique_ptr<QEvent> copy(event->clone());
    QCoreApplication::sendEvent(this, copy.get());
    return copy->isAccepted();
  }
  return QWidget::eventFilter(watched, event);
}

void FieldView3D::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  ensureGraph();
}

void FieldView3D::setScene(const FillScene& scene) {
  m_scene = scene;
  m_stepValues = scene.fill.values.empty() ? scene.blockValues : scene.fill.values;
  m_samples = sampleGridFor(scene.field.width(), scene.field.height(), kMaxSamples);
  rebuild();
}

void FieldView3D::setField(SurfaceField field) {
  if (field == m_field)
    return;
  m_field = field;
  m_fieldBox->setCurrentIndex(static_cast<int>(field));
  rebuild();
}

void FieldView3D::setStage(FieldStage stage) {
  setField(stage == FieldStage::AfterFill ? SurfaceField::Filled : SurfaceField::Raw);
}

FieldStage FieldView3D::stage() const {
  return m_field == SurfaceField::Filled ? FieldStage::AfterFill : FieldStage::BeforeFill;
}

void FieldView3D::setScale(FieldScale scale) {
  if (scale == m_scale)
    return;
  m_scale = scale;
  m_scaleBox->setCurrentIndex(static_cast<int>(scale));
  rebuild();
}

void FieldView3D::setHeightClamp(double clamp) {
  clamp = std::clamp(clamp, 1.0 / kClampSteps, 1.0);
  if (clamp == m_clamp)
    return;
  m_clamp = clamp;
  m_clampSlider->setValue(static_cast<int>(std::lround(clamp * kClampSteps)));
  m_clampLabel->setText(
      tr("Clamp %1 %").arg(QLocale().toString(static_cast<int>(std::lround(clamp * 100)))));
  rebuild();
}

void FieldView3D::setStepValues(const std::vector<double>& values) {
  m_stepValues = values;
  if (m_field == SurfaceField::Filled)
    rebuild();
}

void FieldView3D::setPathVisible(bool visible) {
  if (visible == m_pathVisible)
    return;
  m_pathVisible = visible;
  if (!m_values.empty())
    rebuildItems(m_range);
}

float FieldView3D::heightAt(int i, int j) const {
  const QSurfaceDataProxy* proxy = m_series->dataProxy();
  if (j < 0 || j >= proxy->rowCount() || i < 0 || i >= proxy->columnCount())
    return std::nanf("");
  return proxy->itemAt(j, i)->y();
}

QColor FieldView3D::markerColour(markers::Marker kind) const {
  return markers::colourOf(kind);
}

QImage FieldView3D::renderImage(QSize size) {
  if (!ensureGraph())
    return {};
  return m_graph->renderToImage(4, size);
}

QImage FieldView3D::grabView() {
  if (layout())
    layout()->activate();  // shown but not laid out yet: the surface at its place, not its minimum
  QImage image = grab().toImage();
  if (!ensureGraph())
    return image;
  QWidget* container = m_stack->currentWidget();
  const QRect area(container->mapTo(this, QPoint(0, 0)), container->size());
  const QImage surface = renderImage(area.size() * devicePixelRatioF());
  QPainter painter(&image);
  painter.drawImage(QRectF(area), surface);
  return image;
}

QString FieldView3D::exportFigure(const QString& file) {
  if (!ensureGraph())
    return tr("The 3-D view has nothing to export without OpenGL (the \"%1\" platform).")
        .arg(QGuiApplication::platformName());
  QWidget* container = m_stack->currentWidget();
  const QSize size =
      container->width() >= 100 && container->height() >= 100 ? container->size() : QSize(900, 700);
  const QImage image = renderImage(size);
  if (image.isNull())
    return tr("The 3-D view could not be rendered.");
  return bd::exportFigure(
      [image](QPainter& painter, const QRectF& target) { painter.drawImage(target, image); }, size,
      file, tr("Field 3-D"));
}

float FieldView3D::surfaceHeight(double value, const ValueRange& range) const {
  const double cap = range.lower + m_clamp * (range.upper - range.lower);
  const double v = std::clamp(value, range.lower, cap);
  return static_cast<float>(m_scale == FieldScale::Logarithmic ? std::log10(v) : v);
}

float FieldView3D::heightUnder(Point2 p) const {
  if (m_values.empty())
    return 0.0f;
  const int i = std::clamp(static_cast<int>(p.x) / m_samples.stride, 0, m_values.width() - 1);
  const int j = std::clamp(static_cast<int>(p.y) / m_samples.stride, 0, m_values.height() - 1);
  return surfaceHeight(m_values(i, j), m_range);
}

void FieldView3D::rebuild() {
  const BlockLayout& blocks = m_scene.blocks;
  const bool hasBlocks = blocks.count() > 0 && blocks.widthPx == m_samples.width &&
                         blocks.heightPx == m_samples.height;
  const bool filled = m_field == SurfaceField::Filled && hasBlocks &&
                      m_stepValues.size() >= static_cast<std::size_t>(blocks.nodeCount());
  const bool averages = m_field == SurfaceField::BlockAverages && hasBlocks &&
                        m_scene.blockValues.size() >= static_cast<std::size_t>(blocks.nodeCount());
  m_values = filled     ? sampleBlockValues(blocks, m_stepValues, m_samples)
             : averages ? sampleBlockValues(blocks, m_scene.blockValues, m_samples)
                        : sampleField(m_scene.field, m_samples);
  // The descent over the block values the surface shows (the raw field's blocks: their means).
  m_descent =
      greedyDescent(blocks, filled ? m_stepValues : m_scene.blockValues, m_scene.startBlock());
  if (m_values.empty()) {
    m_series->dataProxy()->resetArray(nullptr);
    m_descentLine.clear();
    m_pathLine.clear();
    return;
  }

  // Colours stay put while stepping: for the filled field, the range is that of the final values.
  const Grid2D<std::uint8_t> mask = sampleMask(m_scene.obstacles, m_samples);
  m_range = colourRange(filled && !m_scene.fill.values.empty()
                            ? sampleBlockValues(blocks, m_scene.fill.values, m_samples)
                            : m_values,
                        mask, m_scale);
  auto* rows = new QSurfaceDataArray;
  rows->reserve(m_samples.rows);
  const float half = m_samples.stride / 2.0f;
  for (int j = 0; j < m_samples.rows; ++j) {
    auto* row = new QSurfaceDataRow(m_samples.cols);
    for (int i = 0; i < m_samples.cols; ++i) {
      (*row)[i].setPosition(QVector3D(i * m_samples.stride + half,
                                      surfaceHeight(m_values(i, j), m_range),
                                      j * m_samples.stride + half));
    }
    rows->append(row);
  }
  m_series->dataProxy()->resetArray(rows);
  rebuildItems(m_range);
  if (!m_graph)
    return;
  m_graph->axisX()->setRange(0, m_samples.width);
  m_graph->axisZ()->setRange(0, m_samples.height);
  // Room above the surface for the lines and markers (items outside the axes are not drawn).
  const float low = surfaceHeight(m_range.lower, m_range);
  const float high = surfaceHeight(m_range.upper, m_range);
  // Round labels (0, 50, 100, ... rather than 4, 53, 102, ...), the range widened to them.
  const double top = high + 0.12 * (high - low) + 1e-3;
  const double step = niceStep((top - low) / 5.0);
  const double floor = std::floor(low / step) * step, ceiling = std::ceil(top / step) * step;
  m_graph->axisY()->setRange(static_cast<float>(floor), static_cast<float>(ceiling));
  m_graph->axisY()->setSegmentCount(
      std::max(1, static_cast<int>(std::lround((ceiling - floor) / step))));
  m_graph->axisY()->setLabelFormat(m_scale == FieldScale::Logarithmic ? QStringLiteral("%.1f")
                                                                      : QStringLiteral("%.0f"));
  m_graph->setHorizontalAspectRatio(static_cast<float>(m_samples.width) /
                                    static_cast<float>(std::max(1, m_samples.height)));
  retitle();
}

void FieldView3D::rebuildItems(const ValueRange& range) {
  // The lines ride a little above the surface, so the surface does not swallow them.
  const float lift =
      0.02f * (surfaceHeight(range.upper, range) - surfaceHeight(range.lower, range));
  const double step = std::max(m_samples.width, m_samples.height) / 260.0;  // beads touch
  auto lineOf = [&](const std::vector<Point2>& corners) {
    std::vector<QVector3D> line;
    for (const Point2& p : densify(corners, std::max(1.0, step)))
      line.emplace_back(static_cast<float>(p.x), heightUnder(p) + lift, static_cast<float>(p.y));
    return line;
  };
  std::vector<Point2> centres;
  for (int id : m_descent)
    centres.push_back(m_scene.blocks.centreOf(id));
  m_descentLine = lineOf(centres);
  m_pathLine = m_pathVisible ? lineOf(m_scene.path) : std::vector<QVector3D>{};
  // The letters float above the surface's highest point, on a string of beads down to the
  // marker, so a raised block in front never hides S or G (#26).
  const float top = surfaceHeight(range.upper, range) + 4 * lift;
  auto markerAt = [&](Point2 p) {
    return QVector3D(static_cast<float>(p.x), heightUnder(p) + 2 * lift, static_cast<float>(p.y));
  };
  auto labelAt = [&](Point2 p) {
    const QVector3D at = markerAt(p);
    return QVector3D(at.x(), std::max(top, at.y() + 2 * lift), at.z());
  };
  m_markerLabels.clear();
  if (m_scene.hasStart())
    m_markerLabels.push_back(labelAt(m_scene.start));
  if (m_scene.hasGoal())
    m_markerLabels.push_back(labelAt(m_scene.goal));
  if (!m_graph)
    return;
  m_graph->removeCustomItems();
  const bool hasMesh = QFile::exists(kSphereMesh);
  auto bead = [&](const QVector3D& at, QColor colour, float size) {
    if (!hasMesh)
      return;
    auto* item = new QCustom3DItem(kSphereMesh, at, QVector3D(size, size, size), QQuaternion(),
                                   swatch(colour));
    item->setShadowCasting(false);
    m_graph->addCustomItem(item);
  };
  for (const QVector3D& p : m_pathLine)
    bead(p, markers::pathColour(), 0.02f);
  for (const QVector3D& p : m_descentLine)
    bead(p, QColor(255, 255, 255), 0.017f);
  auto marker = [&](Point2 p, markers::Marker kind) {
    const QVector3D at = markerAt(p);
    bead(at, markers::colourOf(kind), 0.09f);
    const QVector3D high = labelAt(p);
    constexpr int kString = 12;
    for (int i = 1; i < kString; ++i)
      bead(at + (high - at) * (static_cast<float>(i) / kString), markers::colourOf(kind), 0.012f);
    auto* label = new QCustom3DLabel(markers::letterOf(kind), m_graph->activeTheme()->font(), high,
                                     QVector3D(1.1f, 1.1f, 1.1f), QQuaternion());
    label->setFacingCamera(true);
    label->setBorderEnabled(false);
    label->setTextColor(Qt::white);
    label->setBackgroundColor(markers::colourOf(kind));
    m_graph->addCustomItem(label);
  };
  if (m_scene.hasStart())
    marker(m_scene.start, markers::Marker::Start);
  if (m_scene.hasGoal())
    marker(m_scene.goal, markers::Marker::Goal);
}

void FieldView3D::retitle() {
  if (!m_graph)
    return;
  m_graph->axisX()->setTitle(tr("x (px)"));
  m_graph->axisZ()->setTitle(tr("y (px)"));
  const bool blocks = m_field != SurfaceField::Raw;
  m_graph->axisY()->setTitle(m_scale == FieldScale::Logarithmic
                                 ? tr("log10 value")
                                 : (blocks ? tr("block value") : tr("potential")));
}

void FieldView3D::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) {
    m_texts.retranslate();
  }
  QWidget::changeEvent(event);
}

}  // namespace bd
