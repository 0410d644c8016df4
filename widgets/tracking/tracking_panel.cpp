// SPDX-License-Identifier: MIT
// TrackingPanel: made (the robot and controller form, the figures, the metrics), the problem it
// follows and the setup its form shows. Beside it by job: tracking_panel_figures.cpp (the three
// figures and what a run draws in them), _run.cpp (the simulation, here or in the worker) and
// _export.cpp (figures and log to files).
#include "widgets/tracking/tracking_panel.h"

#include <QEvent>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>
#include <utility>

#include "widgets/tracking/tracking_panel_ui.h"

namespace bd {

TrackingPanel::TrackingPanel(QWidget* parent) : QWidget(parent), m_ui(std::make_unique<Ui>()) {
  // The figures get the dock's height (issue #26: beside the table the three rows of plots had
  // about 270 px at 1600 x 1000 and their y labels crowded): the error table is the tabs' last,
  // the summary line under them.
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(makeSettings());
  QTabWidget* tabs = makeFigures();
  addMetrics(tabs);
  layout->addWidget(tabs, 1);
  layout->addWidget(m_ui->summary);

  Ui& ui = *m_ui;
  connect(ui.runButton, &QPushButton::clicked, this, &TrackingPanel::onRunClicked);
  connect(ui.exportPlots, &QPushButton::clicked, this, &TrackingPanel::onExportPlotsClicked);
  connect(ui.exportLog, &QPushButton::clicked, this, &TrackingPanel::onExportLogClicked);
  clearResult();
}

TrackingPanel::~TrackingPanel() = default;

// The robot and controller form, with Run and the two exports.
QWidget* TrackingPanel::makeSettings() {
  Ui& ui = *m_ui;
  auto* settings = new QGroupBox;
  m_texts.bind([settings] { settings->setTitle(tr("Robot and controller")); });
  // Two rows (issue #26: in one the form was 1360-1540 px wide and grew a 1024 px window): the
  // robot, the gains and the buttons, then the start's offset and the noise; in German the
  // buttons beside the offsets made that row wider than a 1024 px window.
  auto* rows = new QVBoxLayout(settings);
  QHBoxLayout* form = new QHBoxLayout;
  rows->addLayout(form);
  QHBoxLayout* const firstRow = form;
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
  form->addStretch(1);
  form = new QHBoxLayout;
  rows->addLayout(form);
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
  firstRow->addWidget(ui.runButton);
  firstRow->addWidget(ui.exportPlots);
  firstRow->addWidget(ui.exportLog);
  return settings;
}

// The paper's error table (a tab beside the figures) and the summary line under them.
void TrackingPanel::addMetrics(QTabWidget* tabs) {
  Ui& ui = *m_ui;
  // Metrics: the paper's table plus the position figures.
  m_table = new QTableWidget(5, 4);
  m_table->setObjectName("metricsTable");
  m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  m_table->setMinimumHeight(100);
  tabs->addTab(m_table, QString());
  ui.summary = new QLabel;
  m_texts.bind([this] {
    Ui& ui = *m_ui;
    ui.refCurve->setName(tr("reference"));
    ui.drivenCurve->setName(tr("driven"));
    ui.liveCurve->setName(tr("robot on the link"));
    ui.tabs->setTabText(0, tr("Tracking"));
    ui.tabs->setTabText(1, tr("Commands"));
    ui.tabs->setTabText(2, tr("Trajectory"));
    ui.tabs->setTabText(3, tr("Errors"));
    ui.tabs->setTabToolTip(3, tr("The tracking errors of the last run: maximum, mean absolute, "
                                 "root mean square and final"));
    m_table->setHorizontalHeaderLabels({tr("Max abs."), tr("MAE"), tr("RMSE"), tr("Final")});
    m_table->setVerticalHeaderLabels(
        {tr("X (m)"), tr("Y (m)"), tr("θ (rad)"), tr("Position (m)"), tr("Cross-track (m)")});
    for (QCustomPlot* plot : {ui.tracking, ui.commands, ui.trajectory})
      plot->replot();
  });
  setSummary([] { return tr("Set a path, then Run."); });
  ui.summary->setWordWrap(true);
}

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

void TrackingPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) {
    m_texts.retranslate();
    m_ui->summary->setText(m_summary());
  }
  QWidget::changeEvent(event);
}

}  // namespace bd
