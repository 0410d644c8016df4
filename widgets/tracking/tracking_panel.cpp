// SPDX-License-Identifier: MIT
#include "widgets/tracking/tracking_panel.h"

#include <qcustomplot.h>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSaveFile>
#include <QSpinBox>
#include <QSplitter>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>
#include <utility>

#include "planner/core/input_error.h"
#include "planner/tracking/tracking_report.h"

namespace bd {

namespace {

const QColor kReference(40, 90, 200);
const QColor kActual(210, 60, 40);
const QColor kLimit(120, 120, 120);
const QColor kLive(245, 140, 20);  // the robot on the link, as on the map canvas

using TextFn = std::function<QString()>;  // a text in the language of the moment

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
  for (QCPAbstractPlottable* p : items)
    p->addToLegend(legend);
}

QCustomPlot* newPlot() {
  auto* plot = new QCustomPlot;
  plot->plotLayout()->clear();
  plot->setAutoAddPlottableToLegend(false);
  plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  plot->setMinimumSize(480, 360);
  plot->setLayoutDirection(Qt::LeftToRight);  // x to the right in every language
  return plot;
}

// A number shown to a person: in the language's digits and separators.
QString number(double v) {
  return QLocale().toString(v, 'g', 4);
}

}  // namespace

struct TrackingPanel::Ui {
  QComboBox* profile = nullptr;
  QDoubleSpinBox* speed = nullptr;
  QDoubleSpinBox* k1 = nullptr;
  QDoubleSpinBox* k2 = nullptr;
  QDoubleSpinBox* k3 = nullptr;
  QDoubleSpinBox* offsetX = nullptr;
  QDoubleSpinBox* offsetY = nullptr;
  QDoubleSpinBox* offsetTheta = nullptr;
  QDoubleSpinBox* noise = nullptr;
  QSpinBox* seed = nullptr;
  QPushButton* runButton = nullptr;
  QPushButton* exportPlots = nullptr;
  QPushButton* exportLog = nullptr;
  QLabel* summary = nullptr;
  QTabWidget* tabs = nullptr;

  QCustomPlot* tracking = nullptr;  // the paper's figure: 3 x 2
  QCustomPlot* commands = nullptr;  // v and w with their limits
  QCustomPlot* trajectory = nullptr;

  QCPGraph* stateRef[3] = {};
  QCPGraph* stateActual[3] = {};
  QCPGraph* stateError[3] = {};
  QCPGraph* v = nullptr;
  QCPGraph* vd = nullptr;
  QCPGraph* vLimits[2] = {};
  QCPGraph* w = nullptr;
  QCPGraph* wd = nullptr;
  QCPGraph* wLimits[2] = {};
  QCPColorMap* map = nullptr;
  QCPCurve* refCurve = nullptr;
  QCPCurve* drivenCurve = nullptr;
  QCPCurve* liveCurve = nullptr;

  QCustomPlot* figure(Figure f) const {
    switch (f) {
      case Figure::Tracking:
        return tracking;
      case Figure::Commands:
        return commands;
      case Figure::Trajectory:
        return trajectory;
    }
    return tracking;
  }
};

TrackingPanel::TrackingPanel(QWidget* parent) : QWidget(parent), m_ui(std::make_unique<Ui>()) {
  Ui& ui = *m_ui;
  auto* layout = new QVBoxLayout(this);

  // Settings.
  auto* settings = new QGroupBox;
  m_texts.bind([settings] { settings->setTitle(tr("Robot and controller")); });
  auto* form = new QHBoxLayout(settings);
  const auto spin = [&](double lo, double hi, double value, int decimals, double step, TextFn tip) {
    auto* s = new QDoubleSpinBox;
    s->setRange(lo, hi);
    s->setDecimals(decimals);
    s->setSingleStep(step);
    s->setValue(value);
    m_texts.bind([s, tip] { s->setToolTip(tip()); });
    return s;
  };
  const auto labelled = [&](TextFn text, QWidget* w) {
    auto* label = new QLabel;
    m_texts.bind([label, text] { label->setText(text()); });
    form->addWidget(label);
    form->addWidget(w);
  };
  ui.profile = new QComboBox;
  for (const auto& name : robotProfileNames())
    ui.profile->addItem(QString::fromStdString(name));
  m_texts.bind([this] {
    Ui& ui = *m_ui;
    ui.profile->setToolTip(tr("Robot profile: speed, turn rate and acceleration limits"));
  });
  labelled([] { return tr("Robot"); }, ui.profile);
  const KanayamaGains gains;
  ui.speed = spin(0.05, 1.2, TrajectoryOptions{}.desiredSpeed, 2, 0.05,
                  [] { return tr("Desired speed v_d on straight stretches (m/s)"); });
  labelled([] { return tr("v_d"); }, ui.speed);
  ui.k1 = spin(0.01, 1000, gains.k1, 2, 0.5,
               [] { return tr("k1: gain on the along-track error (1/s)"); });
  ui.k2 = spin(0.01, 1000, gains.k2, 2, 1.0,
               [] { return tr("k2: gain on the cross-track error (1/m^2)"); });
  ui.k3 =
      spin(0.01, 1000, gains.k3, 2, 0.5, [] { return tr("k3: gain on the heading error (1/m)"); });
  labelled([] { return tr("k1"); }, ui.k1);
  labelled([] { return tr("k2"); }, ui.k2);
  labelled([] { return tr("k3"); }, ui.k3);
  ui.offsetX = spin(-5, 5, 0, 3, 0.05, [] { return tr("Initial offset in x (m)"); });
  ui.offsetY = spin(-5, 5, 0, 3, 0.05, [] { return tr("Initial offset in y (m)"); });
  ui.offsetTheta = spin(-M_PI, M_PI, 0, 3, 0.05, [] { return tr("Initial heading offset (rad)"); });
  labelled([] { return tr("Offset x"); }, ui.offsetX);
  labelled([] { return tr("y"); }, ui.offsetY);
  labelled([] { return tr("θ"); }, ui.offsetTheta);
  ui.noise = spin(0, 1, 0, 3, 0.01,
                  [] { return tr("Process noise on v and w, standard deviation per step"); });
  labelled([] { return tr("Noise"); }, ui.noise);
  ui.seed = new QSpinBox;
  ui.seed->setRange(0, 1 << 30);
  ui.seed->setValue(1);
  labelled([] { return tr("Seed"); }, ui.seed);
  form->addStretch(1);
  ui.runButton = new QPushButton;
  ui.exportPlots = new QPushButton;
  ui.exportLog = new QPushButton;
  m_texts.bind([this] {
    Ui& ui = *m_ui;
    ui.seed->setToolTip(tr("Seed of the process noise"));
    ui.runButton->setText(tr("Run"));
    ui.exportPlots->setText(tr("Export plot…"));
    ui.exportLog->setText(tr("Export log…"));
  });
  form->addWidget(ui.runButton);
  form->addWidget(ui.exportPlots);
  form->addWidget(ui.exportLog);
  layout->addWidget(settings);

  // Figures.
  ui.tabs = new QTabWidget;
  ui.tracking = newPlot();
  const TextFn names[3] = {[] { return tr("X (m)"); }, [] { return tr("Y (m)"); },
                           [] { return tr("θ (rad)"); }};
  const QString letters[6] = {"(a)", "(b)", "(c)", "(d)", "(e)", "(f)"};
  const TextFn time = [] { return tr("t (s)"); };
  for (int i = 0; i < 3; ++i) {
    QCPAxisRect* left = addAxisRect(m_texts, ui.tracking, i, 0, time,
                                    [l = letters[2 * i], n = names[i]] { return l + " " + n(); });
    QCPAxisRect* right = addAxisRect(
        m_texts, ui.tracking, i, 1, time,
        [l = letters[2 * i + 1], n = names[i]] { return l + " " + tr("error ") + n(); });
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

  // Metrics: the paper's table plus the position figures.
  m_table = new QTableWidget(5, 4);
  m_table->setObjectName("metricsTable");
  m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  m_table->setMinimumHeight(170);
  ui.summary = new QLabel;
  m_texts.bind([this] {
    Ui& ui = *m_ui;
    ui.refCurve->setName(tr("reference"));
    ui.drivenCurve->setName(tr("driven"));
    ui.liveCurve->setName(tr("robot on the link"));
    ui.tabs->setTabText(0, tr("Tracking"));
    ui.tabs->setTabText(1, tr("Commands"));
    ui.tabs->setTabText(2, tr("Trajectory"));
    m_table->setHorizontalHeaderLabels({tr("Max abs."), tr("MAE"), tr("RMSE"), tr("Final")});
    m_table->setVerticalHeaderLabels(
        {tr("X (m)"), tr("Y (m)"), tr("θ (rad)"), tr("Position (m)"), tr("Cross-track (m)")});
    for (QCustomPlot* plot : {ui.tracking, ui.commands, ui.trajectory})
      plot->replot();
  });
  setSummary([] { return tr("Set a path, then Run."); });
  ui.summary->setWordWrap(true);
  auto* bottom = new QWidget;
  auto* bottomLayout = new QVBoxLayout(bottom);
  bottomLayout->setContentsMargins(0, 0, 0, 0);
  bottomLayout->addWidget(m_table);
  bottomLayout->addWidget(ui.summary);

  auto* splitter = new QSplitter(Qt::Vertical);
  splitter->addWidget(ui.tabs);
  splitter->addWidget(bottom);
  splitter->setStretchFactor(0, 4);
  splitter->setStretchFactor(1, 1);
  layout->addWidget(splitter, 1);

  connect(ui.runButton, &QPushButton::clicked, this, &TrackingPanel::onRunClicked);
  connect(ui.exportPlots, &QPushButton::clicked, this, &TrackingPanel::onExportPlotsClicked);
  connect(ui.exportLog, &QPushButton::clicked, this, &TrackingPanel::onExportLogClicked);
  clearResult();
}

TrackingPanel::~TrackingPanel() = default;

void TrackingPanel::setSummary(std::function<QString()> text) {
  m_summary = std::move(text);
  m_ui->summary->setText(m_summary());
}

void TrackingPanel::setProblem(const OccupancyGrid& map, const Path& path) {
  m_map = map;
  m_path = path;
  ++m_generation;  // a run in flight is for the old path: its result is dropped
  setRunning(false);
  clearResult();
  Ui& ui = *m_ui;
  QCPColorMapData* data = ui.map->data();
  data->setSize(map.width(), map.height());
  data->setRange(QCPRange(0.5, map.width() - 0.5), QCPRange(0.5, map.height() - 0.5));
  for (int r = 0; r < map.height(); ++r)
    for (int c = 0; c < map.width(); ++c)
      data->setCell(c, r, map.isFree(c, r) ? 0.0 : 1.0);
  ui.map->rescaleDataRange(false);
  ui.map->setDataRange(QCPRange(0, 1));
  QCPAxisRect* rect = ui.trajectory->axisRect(0);
  rect->axis(QCPAxis::atBottom)->setRange(0, map.width());
  rect->axis(QCPAxis::atLeft)->setRange(0, map.height());
  showLiveTrail();  // replots
  setSummary([this, points = path.size()] {
    return hasProblem() ? tr("Path of %L1 points ready: press Run.").arg(points)
                        : tr("Set a path, then Run.");
  });
}

TrackingSetup TrackingPanel::setup() const {
  const Ui& ui = *m_ui;
  TrackingSetup s;
  if (const auto p = findRobotProfile(ui.profile->currentText().toStdString()))
    s.profile = *p;
  if (m_robotRadius > 0.0)
    s.profile.footprintRadius = m_robotRadius;
  s.trajectory.desiredSpeed = ui.speed->value();
  s.gains = {ui.k1->value(), ui.k2->value(), ui.k3->value()};
  s.simulation.initialOffset = {ui.offsetX->value(), ui.offsetY->value(), ui.offsetTheta->value()};
  s.simulation.noiseStd = ui.noise->value();
  s.simulation.seed = static_cast<std::uint64_t>(ui.seed->value());
  return s;
}

void TrackingPanel::setSetup(const TrackingSetup& s) {
  Ui& ui = *m_ui;
  const int index = ui.profile->findText(QString::fromStdString(s.profile.name));
  if (index >= 0)
    ui.profile->setCurrentIndex(index);
  ui.speed->setValue(s.trajectory.desiredSpeed);
  ui.k1->setValue(s.gains.k1);
  ui.k2->setValue(s.gains.k2);
  ui.k3->setValue(s.gains.k3);
  ui.offsetX->setValue(s.simulation.initialOffset.x);
  ui.offsetY->setValue(s.simulation.initialOffset.y);
  ui.offsetTheta->setValue(s.simulation.initialOffset.theta);
  ui.noise->setValue(s.simulation.noiseStd);
  ui.seed->setValue(static_cast<int>(s.simulation.seed));
}

TrackingPanel::Outcome TrackingPanel::simulate(const OccupancyGrid& map, const Path& path,
                                               const TrackingSetup& setup) {
  Outcome outcome;
  try {
    outcome.run = trackPath(map, path, setup);
  } catch (const InputError& e) {
    outcome.error = e.what();
  }
  return outcome;
}

bool TrackingPanel::present(Outcome outcome) {
  if (!outcome.run) {
    clearResult();
    setSummary([error = QString::fromStdString(outcome.error)] { return error; });
    emit failed(QString::fromStdString(outcome.error));
    return false;
  }
  m_run = std::move(outcome.run);
  showRun();
  Path driven;
  driven.reserve(m_run->result.steps.size());
  for (const TrackingStep& s : m_run->result.steps)
    driven.push_back(m_map.toPixel({s.actual.x, s.actual.y}));
  emit drivenTrajectoryChanged(driven);
  emit finished();
  return true;
}

bool TrackingPanel::run() {
  if (!hasProblem()) {
    emit failed(tr("There is no path to follow: plan one first."));
    return false;
  }
  ++m_generation;  // a run in flight is stale now
  setRunning(false);
  return present(simulate(m_map, m_path, setup()));
}

void TrackingPanel::start() {
  if (!hasProblem()) {
    emit failed(tr("There is no path to follow: plan one first."));
    return;
  }
  const quint64 generation = ++m_generation;
  setRunning(true);
  m_simulator.post([this, generation, map = m_map, path = m_path, setup = setup()] {
    if (generation != m_generation)
      return;  // a newer run or problem came while this one waited: only the newest counts
    Outcome outcome = simulate(map, path, setup);
    m_inbox.post(
        [this, generation, outcome = std::move(outcome)] { receive(generation, outcome); });
  });
}

void TrackingPanel::receive(quint64 generation, Outcome outcome) {
  if (generation != m_generation)
    return;  // stale: the problem changed, or run() ran meanwhile
  setRunning(false);
  const bool userRun = std::exchange(m_userRun, false);
  const std::string error = outcome.error;
  if (!present(std::move(outcome)) && userRun)
    QMessageBox::warning(this, tr("Tracking"), QString::fromStdString(error));
}

void TrackingPanel::setRunning(bool running) {
  m_running = running;
  m_ui->runButton->setEnabled(!running);
  if (running)
    setSummary([] { return tr("Simulating the robot along the path..."); });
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

bool TrackingPanel::exportFigure(Figure figure, const QString& fileName, QString* error) const {
  const auto fail = [&](const QString& why) {
    if (error)
      *error = why;
    return false;
  };
  if (!m_run)
    return fail(tr("Nothing to export: run the tracking first."));
  const QString suffix = QFileInfo(fileName).suffix().toLower();
  if (suffix != "png" && suffix != "pdf")
    return fail(tr("%1: choose a .png or .pdf file name").arg(fileName));
  // Written next to the target and renamed over it: a failed export leaves the old file.
  const QString temporary = fileName + ".part." + suffix;
  QCustomPlot* plot = m_ui->figure(figure);
  const int width = 1200, height = figure == Figure::Commands ? 700 : 1000;
  const bool ok = suffix == "png" ? plot->savePng(temporary, width, height)
                                  : plot->savePdf(temporary, width, height);
  if (!ok) {
    QFile::remove(temporary);
    return fail(tr("%1: cannot be written").arg(fileName));
  }
  QFile::remove(fileName);
  if (!QFile::rename(temporary, fileName)) {
    QFile::remove(temporary);
    return fail(tr("%1: cannot be written").arg(fileName));
  }
  return true;
}

bool TrackingPanel::exportLog(const QString& fileName, QString* error) const {
  if (!m_run) {
    if (error)
      *error = tr("Nothing to export: run the tracking first.");
    return false;
  }
  QSaveFile file(fileName);
  const QByteArray text = QByteArray::fromStdString(trackingLogCsv(m_run->result));
  if (!file.open(QIODevice::WriteOnly) || file.write(text) != text.size() || !file.commit()) {
    if (error)
      *error = tr("%1: cannot be written (%2)").arg(fileName, file.errorString());
    return false;
  }
  return true;
}

void TrackingPanel::onRunClicked() {
  if (!hasProblem()) {
    QMessageBox::warning(this, tr("Tracking"), tr("There is no path to follow: plan one first."));
    return;
  }
  m_userRun = true;
  start();
}

void TrackingPanel::onExportPlotsClicked() {
  const Figure figure = static_cast<Figure>(m_ui->tabs->currentIndex());
  const QString fileName = QFileDialog::getSaveFileName(this, tr("Export plot"), "tracking.png",
                                                        tr("PNG image (*.png);;PDF (*.pdf)"));
  if (fileName.isEmpty())
    return;
  QString error;
  if (!exportFigure(figure, fileName, &error))
    QMessageBox::warning(this, tr("Export plot"), error);
}

void TrackingPanel::onExportLogClicked() {
  const QString fileName =
      QFileDialog::getSaveFileName(this, tr("Export log"), "tracking_log.csv", tr("CSV (*.csv)"));
  if (fileName.isEmpty())
    return;
  QString error;
  if (!exportLog(fileName, &error))
    QMessageBox::warning(this, tr("Export log"), error);
}

void TrackingPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) {
    m_texts.retranslate();
    m_ui->summary->setText(m_summary());
  }
  QWidget::changeEvent(event);
}

}  // namespace bd
