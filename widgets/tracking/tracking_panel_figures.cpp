// SPDX-License-Identifier: MIT
// TrackingPanel: the three figures (the paper's X, Y and theta with their errors; v and w against
// the robot's limits; the trajectory on the map with a robot on the link) and what a run, a new
// problem or the link's trail draws in them.
#include <QLocale>
#include <QTableWidget>
#include <cmath>

#include "planner/tracking/tracking_report.h"
#include "widgets/tracking/tracking_panel_ui.h"

namespace bd {

namespace {

const QColor kReference(40, 90, 200);
const QColor kActual(210, 60, 40);
const QColor kLimit(120, 120, 120);
const QColor kLive(245, 140, 20);  // the robot on the link, as on the map canvas

QCPAxisRect* addAxisRect(Retranslator& texts, QCustomPlot* plot, int row, int column,
                         const TextFn& xLabel, const TextFn& yLabel) {
  auto* rect = new QCPAxisRect(plot);
  plot->plotLayout()->addElement(row, column, rect);
  texts.bind([rect, xLabel, yLabel] {
    rect->axis(QCPAxis::atBottom)->setLabel(xLabel());
    rect->axis(QCPAxis::atLeft)->setLabel(yLabel());
  });
  rect->setupFullAxesBox(true);
  return rect;
}

// A row's name inside its plot, top left and level: a rotated axis title needs more than a third
// of a short dock's height, and crowded the next row's (#26).
void addCaption(Retranslator& texts, QCPAxisRect* rect, const TextFn& text) {
  auto* caption = new QCPItemText(rect->parentPlot());
  caption->setClipAxisRect(rect);
  caption->position->setAxisRect(rect);
  caption->position->setType(QCPItemPosition::ptAxisRectRatio);
  caption->position->setCoords(0, 0);
  caption->setPositionAlignment(Qt::AlignLeft | Qt::AlignTop);
  caption->setPadding(QMargins(4, 1, 4, 1));
  caption->setBrush(QBrush(QColor(255, 255, 255, 200)));
  texts.bind([caption, text] { caption->setText(text()); });
}

QCPGraph* addGraph(Retranslator& texts, QCPAxisRect* rect, const TextFn& name, const QColor& color,
                   Qt::PenStyle style = Qt::SolidLine, double width = 1.5) {
  QCPGraph* g =
      rect->parentPlot()->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
  texts.bind([g, name] { g->setName(name()); });
  QPen pen(color, width, style);
  g->setPen(pen);
  return g;
}

void addLegend(QCPAxisRect* rect, std::initializer_list<QCPAbstractPlottable*> items) {
  auto* legend = new QCPLegend;
  rect->insetLayout()->addElement(legend, Qt::AlignTop | Qt::AlignRight);
  legend->setLayer("legend");
  legend->setFont(QFont(legend->font().family(), 8));
  legend->setBrush(QBrush(QColor(255, 255, 255, 200)));
  legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);  // one line: a short row keeps its curves
  legend->setWrap(0);
  for (QCPAbstractPlottable* p : items)
    p->addToLegend(legend);
}

QCustomPlot* newPlot() {
  auto* plot = new QCustomPlot;
  plot->plotLayout()->clear();
  plot->setAutoAddPlottableToLegend(false);
  plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  // Three rows of plots (issue #26: at 480 x 360 a 1024 x 768 window grew; a smaller dock scrolls).
  plot->setMinimumSize(320, 300);
  plot->setLayoutDirection(Qt::LeftToRight);  // x to the right in every language
  return plot;
}

// A number shown to a person: in the language's digits and separators.
QString number(double v) {
  return QLocale().toString(v, 'g', 4);
}

}  // namespace

// The three figures, each a tab.
QTabWidget* TrackingPanel::makeFigures() {
  Ui& ui = *m_ui;
  ui.tabs = new QTabWidget;
  ui.tracking = newPlot();
  const TextFn names[3] = {[] { return tr("X (m)"); }, [] { return tr("Y (m)"); },
                           [] { return tr("θ (rad)"); }};
  const QString letters[6] = {"(a)", "(b)", "(c)", "(d)", "(e)", "(f)"};
  const TextFn time = [] { return tr("t (s)"); };
  // One time axis title, under the bottom row, and three value ticks a row: rows a third of a
  // dock's height keep their labels apart (#26).
  // Each row's name in a caption inside it.
  const TextFn noTitle = [] { return QString(); };
  for (int i = 0; i < 3; ++i) {
    const TextFn& rowTime = i == 2 ? time : noTitle;
    QCPAxisRect* left = addAxisRect(m_texts, ui.tracking, i, 0, rowTime, noTitle);
    QCPAxisRect* right = addAxisRect(m_texts, ui.tracking, i, 1, rowTime, noTitle);
    addCaption(m_texts, left, [l = letters[2 * i], n = names[i]] { return l + " " + n(); });
    addCaption(m_texts, right, [l = letters[2 * i + 1], n = names[i]] {
      return l + " " + tr("error ") + n();
    });
    for (QCPAxisRect* rect : {left, right})
      rect->axis(QCPAxis::atLeft)->ticker()->setTickCount(3);
    ui.stateRef[i] = addGraph(
        m_texts, left, [] { return tr("reference"); }, kReference, Qt::DashLine, 2.0);
    ui.stateActual[i] = addGraph(
        m_texts, left, [] { return tr("robot"); }, kActual);
    ui.stateError[i] = addGraph(
        m_texts, right, [] { return tr("error"); }, kActual);
    addLegend(left, {ui.stateRef[i], ui.stateActual[i]});
  }
  ui.tabs->addTab(ui.tracking, QString());

  ui.commands = newPlot();
  QCPAxisRect* vRect = addAxisRect(m_texts, ui.commands, 0, 0, time, [] { return tr("v (m/s)"); });
  QCPAxisRect* wRect =
      addAxisRect(m_texts, ui.commands, 1, 0, time, [] { return tr("ω (rad/s)"); });
  for (QCPAxisRect* rect : {vRect, wRect})
    rect->axis(QCPAxis::atLeft)->ticker()->setTickCount(3);
  ui.vd = addGraph(
      m_texts, vRect, [] { return tr("reference v_d"); }, kReference, Qt::DashLine, 2.0);
  ui.v = addGraph(
      m_texts, vRect, [] { return tr("command v"); }, kActual);
  ui.wd = addGraph(
      m_texts, wRect, [] { return tr("reference ω_d"); }, kReference, Qt::DashLine, 2.0);
  ui.w = addGraph(
      m_texts, wRect, [] { return tr("command ω"); }, kActual);
  for (int k = 0; k < 2; ++k) {
    ui.vLimits[k] = addGraph(
        m_texts, vRect, [] { return tr("limit"); }, kLimit, Qt::DotLine, 1.5);
    ui.wLimits[k] = addGraph(
        m_texts, wRect, [] { return tr("limit"); }, kLimit, Qt::DotLine, 1.5);
  }
  addLegend(vRect, {ui.vd, ui.v, ui.vLimits[0]});
  addLegend(wRect, {ui.wd, ui.w, ui.wLimits[0]});
  ui.tabs->addTab(ui.commands, QString());

  ui.trajectory = newPlot();
  QCPAxisRect* mapRect = addAxisRect(
      m_texts, ui.trajectory, 0, 0, [] { return tr("x (px)"); }, [] { return tr("y (px)"); });
  mapRect->axis(QCPAxis::atLeft)->setRangeReversed(true);
  ui.map = new QCPColorMap(mapRect->axis(QCPAxis::atBottom), mapRect->axis(QCPAxis::atLeft));
  QCPColorGradient grey;
  grey.setColorStopAt(0, QColor(255, 255, 255));
  grey.setColorStopAt(1, QColor(60, 60, 60));
  ui.map->setGradient(grey);
  ui.map->setDataRange(QCPRange(0, 1));
  ui.map->setInterpolate(false);
  ui.refCurve = new QCPCurve(mapRect->axis(QCPAxis::atBottom), mapRect->axis(QCPAxis::atLeft));
  ui.refCurve->setPen(QPen(kReference, 2.0, Qt::DashLine));
  ui.drivenCurve = new QCPCurve(mapRect->axis(QCPAxis::atBottom), mapRect->axis(QCPAxis::atLeft));
  ui.drivenCurve->setPen(QPen(kActual, 1.5));
  ui.liveCurve = new QCPCurve(mapRect->axis(QCPAxis::atBottom), mapRect->axis(QCPAxis::atLeft));
  ui.liveCurve->setPen(QPen(kLive, 2.0));
  addLegend(mapRect, {ui.refCurve, ui.drivenCurve, ui.liveCurve});
  ui.tabs->addTab(ui.trajectory, QString());
  return ui.tabs;
}

void TrackingPanel::clearResult() {
  m_run.reset();
  Ui& ui = *m_ui;
  for (int r = 0; r < m_table->rowCount(); ++r)
    for (int c = 0; c < m_table->columnCount(); ++c)
      m_table->setItem(r, c, new QTableWidgetItem(QString()));
  for (QCustomPlot* plot : {ui.tracking, ui.commands}) {
    for (int i = 0; i < plot->graphCount(); ++i)
      plot->graph(i)->data()->clear();
    plot->replot();
  }
  // Until a run gives the reference trajectory, the path itself is the reference.
  QVector<double> px, py;
  for (const Point2& p : m_path) {
    px << p.x;
    py << p.y;
  }
  ui.refCurve->setData(px, py);
  ui.drivenCurve->data()->clear();
  ui.trajectory->replot();
  ui.exportPlots->setEnabled(false);
  ui.exportLog->setEnabled(false);
}

void TrackingPanel::showRun() {
  Ui& ui = *m_ui;
  const TrackingRun& run = *m_run;
  const auto& steps = run.result.steps;
  const int n = static_cast<int>(steps.size());
  QVector<double> t(n), ref[3], act[3], err[3], v(n), vd(n), w(n), wd(n);
  for (int i = 0; i < 3; ++i) {
    ref[i].resize(n);
    act[i].resize(n);
    err[i].resize(n);
  }
  for (int k = 0; k < n; ++k) {
    const TrackingStep& s = steps[k];
    t[k] = s.t;
    ref[0][k] = s.reference.x;
    ref[1][k] = s.reference.y;
    ref[2][k] = s.reference.theta;
    act[0][k] = s.actual.x;
    act[1][k] = s.actual.y;
    act[2][k] = s.actual.theta;
    err[0][k] = s.reference.x - s.actual.x;
    err[1][k] = s.reference.y - s.actual.y;
    err[2][k] = wrapAngle(s.reference.theta - s.actual.theta);
    v[k] = s.v;
    vd[k] = s.vd;
    w[k] = s.w;
    wd[k] = s.wd;
  }
  for (int i = 0; i < 3; ++i) {
    ui.stateRef[i]->setData(t, ref[i], true);
    ui.stateActual[i]->setData(t, act[i], true);
    ui.stateError[i]->setData(t, err[i], true);
  }
  ui.v->setData(t, v, true);
  ui.vd->setData(t, vd, true);
  ui.w->setData(t, w, true);
  ui.wd->setData(t, wd, true);
  const double tEnd = n > 0 ? t.back() : 1.0;
  const RobotProfile& p = run.info.profile;
  for (int k = 0; k < 2; ++k) {
    const double sign = k == 0 ? 1.0 : -1.0;
    ui.vLimits[k]->setData({0.0, tEnd}, {sign * p.maxLinearSpeed, sign * p.maxLinearSpeed}, true);
    ui.wLimits[k]->setData({0.0, tEnd}, {sign * p.maxAngularSpeed, sign * p.maxAngularSpeed}, true);
  }
  for (QCustomPlot* plot : {ui.tracking, ui.commands}) {
    plot->rescaleAxes();
    plot->replot();
  }

  QVector<double> rx, ry, dx, dy;
  for (const TrajectorySample& s : run.reference.samples()) {
    const Point2 px = m_map.toPixel({s.x, s.y});
    rx << px.x;
    ry << px.y;
  }
  for (const TrackingStep& s : steps) {
    const Point2 px = m_map.toPixel({s.actual.x, s.actual.y});
    dx << px.x;
    dy << px.y;
  }
  ui.refCurve->setData(rx, ry);
  ui.drivenCurve->setData(dx, dy);
  ui.trajectory->replot();

  const TrackingMetrics& m = run.result.metrics;
  const auto set = [&](int row, int column, double value) {
    m_table->setItem(row, column, new QTableWidgetItem(number(value)));
  };
  const ErrorStats* rows[3] = {&m.x, &m.y, &m.theta};
  for (int r = 0; r < 3; ++r) {
    set(r, 0, rows[r]->maxAbs);
    set(r, 1, rows[r]->mae);
    set(r, 2, rows[r]->rmse);
    set(r, 3, rows[r]->final);
  }
  set(3, 0, m.maxPositionError);
  set(3, 3, m.finalPositionError);
  set(4, 0, m.maxCrossTrack);
  setSummary([name = QString::fromStdString(p.name), length = run.reference.length(),
              duration = run.reference.duration(), completion = m.completionTime,
              reached = m.reachedGoal, gains = run.info.gains] {
    return tr("%1: reference %2 m in %3 s; completion %4 s%5. Gains %6, %7, %8.")
        .arg(name, number(length), number(duration), number(completion),
             reached ? QString() : tr(" (did not reach the goal tolerance)"), number(gains.k1),
             number(gains.k2), number(gains.k3));
  });
  ui.exportPlots->setEnabled(true);
  ui.exportLog->setEnabled(true);
}

void TrackingPanel::setDrivenTrail(const std::vector<Point2>& world) {
  m_liveTrail = world;
  showLiveTrail();
}

void TrackingPanel::showLiveTrail() {
  QVector<double> x, y;
  x.reserve(static_cast<int>(m_liveTrail.size()));
  y.reserve(static_cast<int>(m_liveTrail.size()));
  for (const Point2& w : m_liveTrail) {
    const Point2 p = m_map.toPixel(w);
    x << p.x;
    y << p.y;
  }
  m_ui->liveCurve->setData(x, y);
  m_ui->trajectory->replot();
}

}  // namespace bd
