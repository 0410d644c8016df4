// SPDX-License-Identifier: MIT
#include "widgets/fieldview/block_search_view.h"

#include <QEvent>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "qcustomplot.h"
#include "widgets/fieldview/plot_marks.h"
#include "widgets/fieldview/field_palette.h"

namespace bd {

struct BlockSearchView::Impl {
  BlockSearch search;
  int round = 0;
  std::vector<Point2> pack, leaders;
  Point2 best;
  std::vector<std::pair<double, double>> curve;

  QCustomPlot* field = nullptr;
  QCPColorMap* map = nullptr;
  QCPGraph* packGraph = nullptr;
  std::vector<QCPGraph*> leaderGraphs;  // alpha, beta, delta (or the one leader)
  std::vector<QCPItemText*> leaderLabels;
  QCPGraph* bestGraph = nullptr;
  QCPItemRect* outline = nullptr;
  QCustomPlot* plot = nullptr;
  QCPGraph* curveGraph = nullptr;
  QCPGraph* nowGraph = nullptr;
};

namespace {

QCPColorGradient gradient() {
  QCPColorGradient g;
  g.clearColorStops();
  for (const auto& [at, colour] : palette::fieldStops())
    g.setColorStopAt(at, colour);
  g.setNanHandling(QCPColorGradient::nhNanColor);
  g.setNanColor(palette::obstacle());
  return g;
}

// The leaders' colours and names: alpha red, beta orange, delta yellow (GWO); one leader in red.
QColor leaderColour(int k) {
  static const QColor colours[] = {QColor(0xd6, 0x27, 0x28), QColor(0xff, 0x7f, 0x0e),
                                   QColor(0xff, 0xd7, 0x00)};
  return colours[std::min(k, 2)];
}

}  // namespace

BlockSearchView::BlockSearchView(QWidget* parent)
    : QWidget(parent), m_impl(std::make_unique<Impl>()) {
  Impl& d = *m_impl;
  d.field = new QCustomPlot(this);
  d.field->setMinimumSize(160, 120);  // the dock's splitter moves freely (#26)
  d.field->setLayoutDirection(Qt::LeftToRight);
  d.field->yAxis->setRangeReversed(true);  // pixel frame, y down as on the map
  d.field->axisRect()->setupFullAxesBox(true);
  d.map = new QCPColorMap(d.field->xAxis, d.field->yAxis);
  d.map->setInterpolate(true);
  d.map->setGradient(gradient());
  d.outline = new QCPItemRect(d.field);
  d.outline->setPen(QPen(Qt::white, 1.5, Qt::DashLine));
  d.outline->setBrush(Qt::NoBrush);
  d.packGraph = markerGraph(d.field, QCPScatterStyle(QCPScatterStyle::ssCircle, QColor(30, 30, 30, 200),
                                                 QColor(255, 255, 255, 170), 9));
  for (int k = 0; k < 3; ++k) {
    d.leaderGraphs.push_back(markerGraph(
        d.field, QCPScatterStyle(QCPScatterStyle::ssDiamond, Qt::black, leaderColour(k), 15 - 2 * k)));
    auto* label = new QCPItemText(d.field);
    label->setPositionAlignment(Qt::AlignLeft | Qt::AlignBottom);
    label->setPadding(QMargins(6 + 4 * k, 0, 0, 2 + 10 * k));  // apart when the leaders meet
    label->setColor(Qt::white);
    label->setFont(QFont(font().family(), 10, QFont::Bold));
    d.leaderLabels.push_back(label);
  }
  d.bestGraph = markerGraph(d.field, QCPScatterStyle(QCPScatterStyle::ssStar, Qt::white, 16));
  connect(d.field, &QCustomPlot::afterLayout, this, &BlockSearchView::fitSquare);

  d.plot = new QCustomPlot(this);
  d.plot->setMinimumSize(160, 130);  // room for three value labels and the axis title
  d.plot->setMaximumHeight(190);
  d.plot->setLayoutDirection(Qt::LeftToRight);
  // A short plot: three value ticks and two lines of labels never collide (#26).
  d.plot->yAxis->ticker()->setTickCount(3);
  d.plot->yAxis->setNumberFormat(QStringLiteral("g"));
  d.plot->yAxis->setNumberPrecision(4);
  d.curveGraph = d.plot->addGraph();
  d.curveGraph->setPen(QPen(QColor(0x1f, 0x4e, 0xd8), 2));
  d.curveGraph->setLineStyle(QCPGraph::lsStepLeft);
  d.nowGraph = markerGraph(d.plot, QCPScatterStyle(QCPScatterStyle::ssDisc, QColor(0xd6, 0x27, 0x28), 9));
  m_texts.bind([this] {
    m_impl->field->xAxis->setLabel(tr("x (px)"));
    m_impl->field->yAxis->setLabel(tr("y (px)"));
    m_impl->plot->xAxis->setLabel(tr("round"));
    m_impl->plot->yAxis->setLabel(tr("best potential"));
    m_impl->field->replot();
    m_impl->plot->replot();
  });

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(d.field, 1);
  layout->addWidget(d.plot);
}

BlockSearchView::~BlockSearchView() = default;

// The block and a margin around it, map pixels square: the ranges are set after every layout of
// the plot (its axis rect's size is known only then), before it is drawn.
void BlockSearchView::fitSquare() {
  QCustomPlot* plot = m_impl->field;
  const BlockGrid::Rect& b = m_impl->search.rect;
  const double m = 0.3 * std::max(b.x1 - b.x0, b.y1 - b.y0);
  QCPRange x(b.x0 - m, b.x1 + m), y(b.y0 - m, b.y1 + m);
  const QRect a = plot->axisRect()->rect();
  if (a.width() > 0 && a.height() > 0 && x.size() > 0 && y.size() > 0) {
    const double perPixel = std::max(x.size() / a.width(), y.size() / a.height());
    x = QCPRange(x.center() - perPixel * a.width() / 2, x.center() + perPixel * a.width() / 2);
    y = QCPRange(y.center() - perPixel * a.height() / 2, y.center() + perPixel * a.height() / 2);
  }
  plot->xAxis->setRange(x);
  plot->yAxis->setRange(y);
}

void BlockSearchView::setSearch(const BlockSearch& search, const Grid2D<double>& background,
                                const BlockGrid::Rect& area, int rounds) {
  Impl& d = *m_impl;
  d.search = search;
  const BlockGrid::Rect& r = area;
  const int cols = std::max(1, background.width()), rows = std::max(1, background.height());
  const double cw = double(r.x1 - r.x0) / cols, ch = double(r.y1 - r.y0) / rows;
  d.map->data()->setSize(cols, rows);
  d.map->data()->setRange(QCPRange(r.x0 + cw / 2, r.x1 - cw / 2), QCPRange(r.y0 + ch / 2, r.y1 - ch / 2));
  double low = INFINITY, high = -INFINITY;
  for (int j = 0; j < background.height(); ++j)
    for (int i = 0; i < background.width(); ++i) {
      const double v = background(i, j);
      d.map->data()->setCell(i, j, v);
      if (std::isfinite(v)) {
        low = std::min(low, v);
        high = std::max(high, v);
      }
    }
  if (std::isfinite(low))
    d.map->setDataRange(QCPRange(low, high > low ? high : low + 1));
  const BlockGrid::Rect& b = search.rect;  // the block itself, outlined
  d.outline->topLeft->setCoords(b.x0, b.y0);
  d.outline->bottomRight->setCoords(b.x1, b.y1);

  d.curve.clear();
  QVector<double> xs, ys;
  for (std::size_t k = 0; k < search.history.rounds.size(); ++k) {
    const double v = search.history.rounds[k].bestValue;
    d.curve.push_back({double(k), v});
    if (std::isfinite(v)) {
      xs.push_back(double(k));
      ys.push_back(v);
    }
  }
  d.curveGraph->setData(xs, ys, true);
  d.plot->rescaleAxes();
  const int span = std::max({1, rounds, static_cast<int>(search.history.rounds.size())});
  d.plot->xAxis->setRange(-0.5, span - 0.5);
  // Whole rounds on the x axis, about six labels whatever the run's length.
  auto ticker = QSharedPointer<QCPAxisTickerFixed>::create();
  ticker->setTickStep(std::max(1.0, std::ceil(span / 6.0)));
  ticker->setScaleStrategy(QCPAxisTickerFixed::ssNone);
  d.plot->xAxis->setTicker(ticker);
  d.plot->yAxis->scaleRange(1.15);
  d.round = 0;
  refresh();
}

void BlockSearchView::setRound(int r) {
  const int last = std::max<int>(0, m_impl->search.history.rounds.size() - 1);
  m_impl->round = std::clamp(r, 0, last);
  refresh();
}

int BlockSearchView::round() const { return m_impl->round; }
std::pair<double, double> BlockSearchView::roundRange() const {
  return {m_impl->plot->xAxis->range().lower, m_impl->plot->xAxis->range().upper};
}
const std::vector<Point2>& BlockSearchView::shownPack() const { return m_impl->pack; }
const std::vector<Point2>& BlockSearchView::shownLeaders() const { return m_impl->leaders; }
Point2 BlockSearchView::shownBest() const { return m_impl->best; }
const std::vector<std::pair<double, double>>& BlockSearchView::convergence() const {
  return m_impl->curve;
}

void BlockSearchView::refresh() {
  Impl& d = *m_impl;
  d.pack.clear();
  d.leaders.clear();
  const auto& rounds = d.search.history.rounds;
  const OptimizerRound* r = rounds.empty() ? nullptr : &rounds[d.round];
  if (r) {
    d.leaders = r->leaders;
    for (const Point2& p : r->agents)
      if (std::find(d.leaders.begin(), d.leaders.end(), p) == d.leaders.end())
        d.pack.push_back(p);
    d.best = r->best;
  }
  auto set = [](QCPGraph* g, const std::vector<Point2>& points) {
    QVector<double> xs, ys;
    for (const Point2& p : points) {
      xs.push_back(p.x);
      ys.push_back(p.y);
    }
    g->setData(xs, ys, true);
  };
  set(d.packGraph, d.pack);
  const bool gwo = d.search.history.optimizer == "gwo";
  static const char* greek[] = {"\u03b1", "\u03b2", "\u03b4"};
  for (int k = 0; k < 3; ++k) {
    const bool has = k < static_cast<int>(d.leaders.size());
    set(d.leaderGraphs[k], has ? std::vector<Point2>{d.leaders[k]} : std::vector<Point2>{});
    d.leaderLabels[k]->setVisible(has && gwo);
    if (has)
      d.leaderLabels[k]->position->setCoords(d.leaders[k].x, d.leaders[k].y);
    d.leaderLabels[k]->setText(QString::fromUtf8(greek[k]));
  }
  set(d.bestGraph, r ? std::vector<Point2>{d.best} : std::vector<Point2>{});
  QVector<double> nx, ny;
  if (r && std::isfinite(r->bestValue)) {
    nx.push_back(d.round);
    ny.push_back(r->bestValue);
  }
  d.nowGraph->setData(nx, ny, true);
  d.field->replot();
  d.plot->replot();
}

QImage BlockSearchView::renderPlots(QSize size) const {
  QImage image(size, QImage::Format_ARGB32);
  image.fill(Qt::white);
  const int plotHeight = std::min(170, size.height() / 3);
  QPainter painter(&image);
  painter.drawPixmap(0, 0, m_impl->field->toPixmap(size.width(), size.height() - plotHeight));
  painter.drawPixmap(0, size.height() - plotHeight,
                     m_impl->plot->toPixmap(size.width(), plotHeight));
  return image;
}

void BlockSearchView::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange)
    m_texts.retranslate();
  QWidget::changeEvent(event);
}

}  // namespace bd
