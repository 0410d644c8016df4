// SPDX-License-Identifier: MIT
// FieldView2D: drawing into the plot: the field at the view's own samples (before or after the
// fill, clipped or full scale), the block grid, the raised block's highlight and the descent, and
// the axes fitted to the plot's area.
#include <limits>

#include "widgets/fieldview/field_palette.h"
#include "widgets/fieldview/field_view_2d_impl.h"
#include "widgets/fieldview/plot_marks.h"
#include "widgets/marker_style.h"

namespace bd {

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
  plot->xAxis->setRange(0, w);
  plot->yAxis->setRange(0, h);
  plot->replot(QCustomPlot::rpImmediateRefresh);  // lays out, so the axis rect has its size
  const QRect area = plot->axisRect()->rect();
  m_impl->fittedArea = area.size();
  // The samples follow the plot's size: resampled when it needs a different stride.
  const SampleGrid wanted = sampleGridFor(m_impl->scene.field.width(), m_impl->scene.field.height(),
                                          Impl::samplesFor(area.size(), devicePixelRatioF()));
  if (!m_impl->scene.field.empty() && wanted.stride != m_impl->samples.stride) {
    m_impl->samples = wanted;
    rebuild();
  }
  // Square map pixels: fit the map's longer side (relative to the plot area) and scale the other.
  if (area.width() > 0 && area.height() > 0) {
    // setScaleRatio keeps the centre, so both axes stay centred on the map.
    if (static_cast<double>(area.width()) / area.height() > static_cast<double>(w) / h) {
      plot->xAxis->setScaleRatio(plot->yAxis, 1.0);
    } else {
      plot->yAxis->setScaleRatio(plot->xAxis, 1.0);
    }
  }
  plot->replot(QCustomPlot::rpQueuedReplot);
}

}  // namespace bd
