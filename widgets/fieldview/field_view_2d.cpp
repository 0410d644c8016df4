// SPDX-License-Identifier: MIT
// Over 500 lines: the 2-D field view's heat map, its overlays (blocks, path, descent, markers),
// its controls and its export share one QCustomPlot and its axes; the drawing of each overlay is
// its own function.
#include "widgets/fieldview/field_view_2d.h"

#include <QCheckBox>
#include <QComboBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QPicture>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>

#include "qcustomplot.h"
#include "widgets/fieldview/plot_marks.h"
#include "widgets/export/figure_export.h"
#include "widgets/fieldview/field_palette.h"
#include "widgets/fieldview/view_export.h"
#include "widgets/marker_style.h"

namespace bd {

struct FieldView2D::Impl {
  FillScene scene;
  FieldStage stage = FieldStage::BeforeFill;
  FieldScale scale = FieldScale::Clipped;
  bool gridVisible = true;
  bool pathVisible = true;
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
  bool fitting = false;  // inside fitAxes: its own layouts are not a resize
};

namespace {

QCPColorGradient fieldGradient() {
  QCPColorGradient g;
  g.clearColorStops();
  for (const auto& [at, colour] : palette::fieldStops())
    g.setColorStopAt(at, colour);
  g.setColorInterpolation(QCPColorGradient::ciRGB);
  g.setLevelCount(256);
  // Obstacle cells are stored as NaN and drawn in the obstacle colour, aligned with the cells.
  g.setNanHandling(QCPColorGradient::nhNanColor);
  g.setNanColor(palette::obstacle());
  return g;
}

// The start and goal as every view draws them (widgets/marker_style.h): a disc with a white rim
// and its letter.
QCPGraph* markerOf(QCustomPlot* plot, markers::Marker kind, QCPItemText** letter) {
  QCPGraph* g = markerGraph(plot, QCPScatterStyle(QCPScatterStyle::ssCircle, QPen(Qt::white, 2.0),
                                                  QBrush(markers::colourOf(kind)), 17));
  auto* text = new QCPItemText(plot);
  text->setText(markers::letterOf(kind));
  QFont font = text->font();
  font.setBold(true);
  font.setPixelSize(10);
  text->setFont(font);
  text->setColor(Qt::white);
  text->setPositionAlignment(Qt::AlignCenter);
  text->setSelectable(false);
  text->setVisible(false);
  *letter = text;
  return g;
}

QCPCurve* pathCurve(QCustomPlot* plot, QPen pen) {
  auto* curve = new QCPCurve(plot->xAxis, plot->yAxis);
  curve->setPen(pen);
  curve->setSelectable(QCP::stNone);
  return curve;
}

// Samples per side for a plot area of `area` device pixels: one per pixel, within bounds.
int samplesFor(QSize area, double devicePixelRatio) {
  const double longer = std::max(area.width(), area.height()) * devicePixelRatio;
  return std::clamp(static_cast<int>(std::ceil(longer)), 256, 2048);
}

}  // namespace

FieldView2D::FieldView2D(QWidget* parent) : QWidget(parent), m_impl(std::make_unique<Impl>()) {
  auto* controls = new QHBoxLayout;
  m_impl->stageBox = new QComboBox(this);
  m_impl->stageBox->addItems({QString(), QString()});
  m_impl->scaleBox = new QComboBox(this);
  m_impl->scaleBox->addItems({QString(), QString(), QString()});
  m_impl->scaleBox->setCurrentIndex(static_cast<int>(m_impl->scale));
  m_impl->gridBox = new QCheckBox(this);
  m_texts.bind([this] {
    // What is drawn, not when: the stepper says which step (#26: "After fill (blocks)" stood
    // beside "Step 0: before the fill"). Stepping past step 0 picks the block values.
    m_impl->stageBox->setItemText(0, tr("Pixel potential"));
    m_impl->stageBox->setItemText(1, tr("Block values at this step"));
    m_impl->stageBox->setToolTip(
        tr("Pixel potential: the potential at every pixel, before any fill.\nBlock values at this "
           "step: each block's value at the stepper's step (its mean before the fill, raised as "
           "the fill goes on), as the planner sees them."));
    m_impl->scaleBox->setItemText(0, tr("Linear"));
    m_impl->scaleBox->setItemText(1, tr("Clipped (95 %)"));
    m_impl->scaleBox->setItemText(2, tr("Logarithmic"));
    m_impl->scaleBox->setToolTip(
        tr("The ridges around obstacles are far higher than the bowl at the goal; clipping or a "
           "logarithmic scale keeps the bowl visible."));
    m_impl->gridBox->setText(tr("Block grid"));
  });
  m_impl->gridBox->setChecked(m_impl->gridVisible);
  m_impl->readout = new QLabel(this);
  m_impl->readout->setTextInteractionFlags(Qt::TextSelectableByMouse);
  // Neither the readout's text nor the longest item may hold the dock wide (#26): they shrink.
  m_impl->readout->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  for (QComboBox* box : {m_impl->stageBox, m_impl->scaleBox}) {
    box->setMinimumWidth(box->fontMetrics().horizontalAdvance(QLatin1Char('x')) * 10);
  }
  controls->addWidget(m_impl->stageBox);
  controls->addWidget(m_impl->scaleBox);
  controls->addWidget(m_impl->gridBox);
  controls->addStretch(1);
  controls->addWidget(m_impl->readout);

  auto* plot = new QCustomPlot(this);
  m_impl->plot = plot;
  plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  plot->setMinimumSize(160, 120);             // the dock's splitter moves freely (#26)
  plot->setLayoutDirection(Qt::LeftToRight);  // x to the right in every language
  m_texts.bind([plot] {
    plot->xAxis->setLabel(tr("x (px)"));
    plot->yAxis->setLabel(tr("y (px)"));
  });
  plot->yAxis->setRangeReversed(true);  // pixel frame: y down, as on the map
  plot->axisRect()->setupFullAxesBox(true);

  m_impl->map = new QCPColorMap(plot->xAxis, plot->yAxis);
  m_impl->map->setInterpolate(false);
  m_impl->map->setGradient(fieldGradient());
  m_impl->colourScale = new QCPColorScale(plot);
  plot->plotLayout()->addElement(0, 1, m_impl->colourScale);
  m_impl->colourScale->setType(QCPAxis::atRight);
  m_impl->colourScale->setBarWidth(14);
  m_impl->colourScale->axis()->setLabel(tr("potential"));
  m_impl->map->setColorScale(m_impl->colourScale);
  m_impl->colourScale->setGradient(fieldGradient());  // the map takes the scale's gradient
  auto* margins = new QCPMarginGroup(plot);
  plot->axisRect()->setMarginGroup(QCP::msBottom | QCP::msTop, margins);
  m_impl->colourScale->setMarginGroup(QCP::msBottom | QCP::msTop, margins);

  m_impl->pathCasing = pathCurve(
      plot, QPen(QColor(255, 255, 255, 200), 4.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
  m_impl->path =
      pathCurve(plot, QPen(markers::pathColour(), 2.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
  m_impl->descent = new QCPCurve(plot->xAxis, plot->yAxis);
  m_impl->descent->setPen(QPen(QColor(255, 255, 255, 230), 2.2));
  m_impl->descent->setScatterStyle(
      QCPScatterStyle(QCPScatterStyle::ssDisc, QColor(255, 255, 255, 230), 5));
  m_impl->descent->setSelectable(QCP::stNone);
  m_impl->trapMark = markerGraph(
      plot,
      QCPScatterStyle(QCPScatterStyle::ssCross, QPen(palette::minimum(), 3.0), Qt::NoBrush, 16));
  m_impl->start = markerOf(plot, markers::Marker::Start, &m_impl->startLetter);
  m_impl->goal = markerOf(plot, markers::Marker::Goal, &m_impl->goalLetter);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addLayout(controls);
  layout->addWidget(plot, 1);
  installExportMenu(this, QStringLiteral("field-2d"),
                    [this](const QString& file) { return exportFigure(file); });

  connect(m_impl->stageBox, &QComboBox::currentIndexChanged, this,
          [this](int i) { setStage(static_cast<FieldStage>(i)); });
  connect(m_impl->scaleBox, &QComboBox::currentIndexChanged, this,
          [this](int i) { setScale(static_cast<FieldScale>(i)); });
  // The plot learns its size late (a hidden tab gets its resize when shown): refit whenever the
  // laid-out axis rect differs from the one the ranges were fitted to.
  connect(plot, &QCustomPlot::afterLayout, this, [this] {
    if (!m_impl->fitting && m_impl->plot->axisRect()->rect().size() != m_impl->fittedArea) {
      QMetaObject::invokeMethod(this, &FieldView2D::fitAxes, Qt::QueuedConnection);
    }
  });
  connect(m_impl->gridBox, &QCheckBox::toggled, this, &FieldView2D::setBlockGridVisible);
  connect(plot, &QCustomPlot::mouseMove, this, [this](QMouseEvent* event) {
    const double x = m_impl->plot->xAxis->pixelToCoord(event->position().x());
    const double y = m_impl->plot->yAxis->pixelToCoord(event->position().y());
    const double v = shownValue(x, y);
    if (std::isnan(v)) {
      m_impl->readout->clear();
      return;
    }
    const int block = m_impl->scene.blocks.blockAt({x, y});
    m_impl->readout->setText(
        block ? tr("(%1, %2)  block %3  %4")
                    .arg(std::floor(x))
                    .arg(std::floor(y))
                    .arg(block)
                    .arg(v, 0, 'f', 1)
              : tr("(%1, %2)  %3").arg(std::floor(x)).arg(std::floor(y)).arg(v, 0, 'f', 1));
    emit hovered(x, y, v);
  });
}

FieldView2D::~FieldView2D() = default;

void FieldView2D::setScene(const FillScene& scene) {
  m_impl->scene = scene;
  m_impl->stepValues = scene.fill.values.empty() ? scene.blockValues : scene.fill.values;
  m_impl->raisedBlock = 0;
  m_impl->neighbours.clear();
  m_impl->samples = sampleGridFor(scene.field.width(), scene.field.height(),
                                  samplesFor(m_impl->plot->size(), devicePixelRatioF()));

  QCustomPlot* plot = m_impl->plot;
  for (QCPItemLine* line : m_impl->gridLines)
    plot->removeItem(line);
  m_impl->gridLines.clear();
  const BlockLayout& blocks = scene.blocks;
  const int w = scene.field.width();
  const int h = scene.field.height();
  // Lines closer than 3 samples would only grey the map out: the grid is left off then.
  if (blocks.blockSize >= 3 * m_impl->samples.stride && blocks.count() > 0) {
    auto addLine = [&](double x0, double y0, double x1, double y1) {
      auto* line = new QCPItemLine(plot);
      line->setPen(QPen(palette::blockGrid(), 1.0));
      line->start->setCoords(x0, y0);
      line->end->setCoords(x1, y1);
      line->setSelectable(false);
      m_impl->gridLines.push_back(line);
    };
    for (int c = 1; c < blocks.cols; ++c)
      addLine(c * blocks.blockSize, 0, c * blocks.blockSize, h);
    for (int r = 1; r < blocks.rows; ++r)
      addLine(0, r * blocks.blockSize, w, r * blocks.blockSize);
  }

  m_impl->goal->data()->clear();
  m_impl->start->data()->clear();
  if (scene.hasGoal())
    m_impl->goal->addData(scene.goal.x, scene.goal.y);
  if (scene.hasStart())
    m_impl->start->addData(scene.start.x, scene.start.y);
  m_impl->goalLetter->position->setCoords(scene.goal.x, scene.goal.y);
  m_impl->goalLetter->setVisible(scene.hasGoal());
  m_impl->startLetter->position->setCoords(scene.start.x, scene.start.y);
  m_impl->startLetter->setVisible(scene.hasStart());
  QVector<double> t, x, y;
  for (const Point2& p : scene.path) {
    t << t.size();
    x << p.x;
    y << p.y;
  }
  m_impl->path->setData(t, x, y);
  m_impl->pathCasing->setData(t, x, y);
  rebuild();
  fitAxes();
}

const FillScene& FieldView2D::scene() const {
  return m_impl->scene;
}

void FieldView2D::setStage(FieldStage stage) {
  if (stage == m_impl->stage)
    return;
  m_impl->stage = stage;
  m_impl->stageBox->setCurrentIndex(static_cast<int>(stage));
  rebuild();
  emit stageChanged(stage);
}

FieldStage FieldView2D::stage() const {
  return m_impl->stage;
}

void FieldView2D::setScale(FieldScale scale) {
  if (scale == m_impl->scale)
    return;
  m_impl->scale = scale;
  m_impl->scaleBox->setCurrentIndex(static_cast<int>(scale));
  rebuild();
}

FieldScale FieldView2D::scale() const {
  return m_impl->scale;
}

void FieldView2D::setBlockGridVisible(bool visible) {
  m_impl->gridVisible = visible;
  m_impl->gridBox->setChecked(visible);
  for (QCPItemLine* line : m_impl->gridLines)
    line->setVisible(visible);
  m_impl->plot->replot(QCustomPlot::rpQueuedReplot);
}

bool FieldView2D::blockGridVisible() const {
  return m_impl->gridVisible;
}

void FieldView2D::setStepValues(const std::vector<double>& values, int raisedBlock,
                                const std::vector<int>& neighbours) {
  m_impl->stepValues = values;
  m_impl->raisedBlock = raisedBlock;
  m_impl->neighbours = neighbours;
  if (m_impl->stage == FieldStage::AfterFill) {
    rebuild();
  } else {
    updateHighlight();
  }
}

const std::vector<int>& FieldView2D::descent() const {
  return m_impl->descentBlocks;
}

void FieldView2D::updateDescent() {
  const FillScene& scene = m_impl->scene;
  const BlockLayout& layout = scene.blocks;
  const bool after = m_impl->stage == FieldStage::AfterFill;
  m_impl->descentBlocks =
      greedyDescent(layout, after ? m_impl->stepValues : scene.blockValues, scene.startBlock());
  m_impl->descent->data()->clear();
  m_impl->trapMark->data()->clear();
  QVector<double> t, x, y;
  for (int id : m_impl->descentBlocks) {  // through each node's own pixels (a cut block's part)
    const Point2 c = layout.centreOf(id);
    t << t.size();
    x << c.x;
    y << c.y;
  }
  m_impl->descent->setData(t, x, y);
  if (!m_impl->descentBlocks.empty() && m_impl->descentBlocks.back() != layout.goalBlock)
    m_impl->trapMark->addData(x.back(), y.back());
}

ValueRange FieldView2D::colourRange() const {
  return m_impl->range;
}

double FieldView2D::shownValue(double x, double y) const {
  const FillScene& scene = m_impl->scene;
  if (x < 0 || y < 0 || x >= scene.field.width() || y >= scene.field.height())
    return std::numeric_limits<double>::quiet_NaN();
  const int c = static_cast<int>(x), r = static_cast<int>(y);
  // Exact at the pixel (not the sample drawn around it): the readout reads the field itself.
  if (showsBlockValues())
    return m_impl->stepValues[scene.blocks.nodeAtCell(c, r) - 1];
  return scene.field.at(c, r);
}

bool FieldView2D::showsBlockValues() const {
  const FillScene& scene = m_impl->scene;
  return m_impl->stage == FieldStage::AfterFill && scene.blocks.count() > 0 &&
         scene.blocks.widthPx == scene.field.width() &&
         scene.blocks.heightPx == scene.field.height() &&
         m_impl->stepValues.size() >= static_cast<std::size_t>(scene.blocks.nodeCount());
}

QSize FieldView2D::sampleSize() const {
  return {m_impl->shown.width(), m_impl->shown.height()};
}

void FieldView2D::setPathVisible(bool visible) {
  if (visible == m_impl->pathVisible)
    return;
  m_impl->pathVisible = visible;
  m_impl->path->setVisible(visible);
  m_impl->pathCasing->setVisible(visible);
  m_impl->plot->replot(QCustomPlot::rpQueuedReplot);
}

bool FieldView2D::pathVisible() const {
  return m_impl->pathVisible;
}

QVector<QPointF> FieldView2D::drawnPath() const {
  QVector<QPointF> points;
  if (!m_impl->pathVisible)
    return points;
  for (const QCPCurveData& d : *m_impl->path->data())
    points << QPointF(d.key, d.value);
  return points;
}

QColor FieldView2D::markerColour(markers::Marker kind) const {
  const QCPGraph* g = kind == markers::Marker::Start ? m_impl->start : m_impl->goal;
  return g->scatterStyle().brush().color();
}

QPointF FieldView2D::plotPosition(double x, double y) const {
  return {m_impl->plot->xAxis->coordToPixel(x), m_impl->plot->yAxis->coordToPixel(y)};
}

QString FieldView2D::exportFigure(const QString& file) {
  QCustomPlot* plot = m_impl->plot;
  if (plot->width() < 100 || plot->height() < 100 || !isVisible())
    renderPlot(QSize(900, 700));  // a hidden tab was never laid out
  const QSize size = plot->size();
  return bd::exportFigure(
      [plot](QPainter& painter, const QRectF& target) {
        // QCustomPlot paints with its own QCPPainter; a QPicture carries its vectors over.
        QPicture picture;
        {
          QCPPainter qcp(&picture);
          qcp.setMode(QCPPainter::pmVectorized);
          qcp.setMode(QCPPainter::pmNoCaching);
          plot->toPainter(&qcp, static_cast<int>(target.width()),
                          static_cast<int>(target.height()));
        }
        painter.drawPicture(target.topLeft(), picture);
      },
      size, file, tr("Field 2-D"));
}

QImage FieldView2D::renderPlot(QSize size) const {
  m_impl->plot->resize(size);
  m_impl->plot->setViewport(QRect(QPoint(0, 0), size));  // a hidden widget gets no resize event
  const_cast<FieldView2D*>(this)->fitAxes();
  return m_impl->plot->toPixmap(size.width(), size.height()).toImage();
}

void FieldView2D::rebuild() {
  const FillScene& scene = m_impl->scene;
  const SampleGrid& samples = m_impl->samples;
  const bool after = showsBlockValues();
  m_impl->shown = after ? sampleBlockValues(scene.blocks, m_impl->stepValues, samples)
                        : sampleField(scene.field, samples);
  m_impl->mask = sampleMask(scene.obstacles, samples);
  // After the fill the colours stay fixed while stepping: the range is that of the final values.
  if (after) {
    const std::vector<double>& final =
        scene.fill.values.empty() ? m_impl->stepValues : scene.fill.values;
    m_impl->range = bd::colourRange(sampleBlockValues(scene.blocks, final, samples), m_impl->mask,
                                    m_impl->scale);
  } else {
    m_impl->range = bd::colourRange(m_impl->shown, m_impl->mask, m_impl->scale);
  }

  const Grid2D<double>& f = m_impl->shown;
  QCPColorMapData* data = m_impl->map->data();
  data->setSize(f.width(), f.height());
  // Cell (i, j) is drawn over the pixels it stands for, centred on their middle.
  const double half = samples.stride / 2.0;
  data->setRange(QCPRange(half, std::max(half, (f.width() - 1) * samples.stride + half)),
                 QCPRange(half, std::max(half, (f.height() - 1) * samples.stride + half)));
  const Grid2D<std::uint8_t>& mask = m_impl->mask;
  const bool masked = mask.width() == f.width() && mask.height() == f.height();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int r = 0; r < f.height(); ++r) {
    for (int c = 0; c < f.width(); ++c)
      data->setCell(c, r, masked && mask(c, r) ? nan : f(c, r));
  }
  const bool log = m_impl->scale == FieldScale::Logarithmic;
  m_impl->colourScale->setDataScaleType(log ? QCPAxis::stLogarithmic : QCPAxis::stLinear);
  if (log) {
    m_impl->colourScale->axis()->setTicker(QSharedPointer<QCPAxisTickerLog>::create());
  } else {
    m_impl->colourScale->axis()->setTicker(QSharedPointer<QCPAxisTicker>::create());
  }
  m_impl->map->setDataRange(QCPRange(m_impl->range.lower, m_impl->range.upper));
  m_impl->colourScale->axis()->setLabel(after ? tr("block value") : tr("potential"));
  updateHighlight();
}

void FieldView2D::updateHighlight() {
  updateDescent();
  QCustomPlot* plot = m_impl->plot;
  for (QCPItemRect* rect : m_impl->highlight)
    plot->removeItem(rect);
  m_impl->highlight.clear();
  const BlockLayout& blocks = m_impl->scene.blocks;
  auto outline = [&](int id, QPen pen) {
    if (!blocks.containsNode(id))
      return;
    const BlockGrid::Rect r = blocks.rect(id);
    auto* rect = new QCPItemRect(plot);
    rect->topLeft->setCoords(r.x0, r.y0);
    rect->bottomRight->setCoords(r.x1, r.y1);
    rect->setPen(pen);
    rect->setSelectable(false);
    m_impl->highlight.push_back(rect);
  };
  // The step's block is a fact about the filled field: outlined in the AfterFill stage only.
  const bool after = m_impl->stage == FieldStage::AfterFill;
  if (after)
    for (int n : m_impl->neighbours)
      outline(n, QPen(palette::neighbour(), 1.5, Qt::DashLine));
  if (after)
    outline(m_impl->raisedBlock, QPen(palette::raised(), 2.5));
  plot->replot(QCustomPlot::rpQueuedReplot);
}

void FieldView2D::fitAxes() {
  const int w = std::max(1, m_impl->scene.field.width());
  const int h = std::max(1, m_impl->scene.field.height());
  QCustomPlot* plot = m_impl->plot;
  m_impl->fitting = true;
  plot->xAxis->setRange(0, w);
  plot->yAxis->setRange(0, h);
  plot->plotLayout()->setMargins(QMargins());
  plot->replot(QCustomPlot::rpImmediateRefresh);  // lays out, so the axis rect has its size
  const QRect area = plot->axisRect()->rect();
  // The samples follow the plot's size: resampled when it needs a different stride.
  const SampleGrid wanted = sampleGridFor(m_impl->scene.field.width(), m_impl->scene.field.height(),
                                          samplesFor(area.size(), devicePixelRatioF()));
  if (!m_impl->scene.field.empty() && wanted.stride != m_impl->samples.stride) {
    m_impl->samples = wanted;
    rebuild();
  }
  // Square map pixels and axes that span the map, 0..width and 0..height (#26: -150..250 on a
  // 100 px map): the layout's margins take the room the map's shape leaves over.
  if (area.width() > 0 && area.height() > 0) {
    const double sx = static_cast<double>(area.width()) / w;
    const double sy = static_cast<double>(area.height()) / h;
    QMargins spare;
    if (sx > sy) {
      const int extra = area.width() - static_cast<int>(std::lround(sy * w));
      spare = QMargins(extra / 2, 0, extra - extra / 2, 0);
    } else {
      const int extra = area.height() - static_cast<int>(std::lround(sx * h));
      spare = QMargins(0, extra / 2, 0, extra - extra / 2);
    }
    plot->plotLayout()->setMargins(spare);
    plot->replot(QCustomPlot::rpImmediateRefresh);
  }
  m_impl->fittedArea = plot->axisRect()->rect().size();
  m_impl->fitting = false;
  plot->replot(QCustomPlot::rpQueuedReplot);
}

QRectF FieldView2D::axisRanges() const {
  const QCPRange x = m_impl->plot->xAxis->range(), y = m_impl->plot->yAxis->range();
  return {x.lower, y.lower, x.size(), y.size()};
}

void FieldView2D::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  fitAxes();
}

void FieldView2D::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) {
    m_texts.retranslate();
    if (!m_impl->scene.field.empty())
      rebuild();  // the colour scale's title says what is shown
    else
      m_impl->colourScale->axis()->setLabel(tr("potential"));
  }
  QWidget::changeEvent(event);
}

}  // namespace bd
