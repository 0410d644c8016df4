// SPDX-License-Identifier: MIT
#include "widgets/compare/compare_panel.h"

#include <QDir>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTableView>
#include <QVBoxLayout>
#include <algorithm>

#include "widgets/canvas/map_canvas.h"
#include "widgets/compare/compare_chart.h"
#include "widgets/compare/compare_csv.h"
#include "widgets/compare/compare_figure.h"
#include "widgets/compare/compare_run.h"
#include "widgets/compare/compare_views.h"
#include "widgets/compare/compare_table_model.h"
#include "widgets/document/map_document.h"
#include "widgets/export/figure_export.h"
#include "widgets/common/prompter.h"

namespace bd {

namespace {

constexpr int kIdRole = Qt::UserRole;

QPushButton* newButton(QWidget* parent, const char* objectName) {
  auto* button = new QPushButton(parent);
  button->setObjectName(QString::fromLatin1(objectName));
  return button;
}

}  // namespace

ComparePanel::ComparePanel(MapDocument* document, MapCanvas* canvas, Prompter* prompter,
                           PlanWorker::Factory factory, QWidget* parent)
    : QWidget(parent),
      m_document(document),
      m_canvas(canvas),
      m_prompter(prompter),
      m_run(new CompareRun(std::move(factory), this)),
      m_model(new CompareTableModel(this)) {
  if (!m_prompter) {
    m_ownPrompter = std::make_unique<MessageBoxPrompter>();
    m_prompter = m_ownPrompter.get();
  }
  m_planners = new QListWidget(this);
  m_planners->setObjectName(QStringLiteral("comparePlanners"));
  for (const CompareEntry& entry : compareEntries()) {
    auto* item = new QListWidgetItem(m_planners);
    item->setData(kIdRole, QString::fromStdString(entry.id));
    item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsUserCheckable);
    item->setCheckState(entry.tickedByDefault ? Qt::Checked : Qt::Unchecked);
    m_texts.bind([item, entry] { item->setText(compareEntryLabel(entry)); });
  }
  m_planners->setMinimumWidth(150);
  m_runButton = newButton(this, "compareRun");
  m_cancelButton = newButton(this, "compareCancel");
  m_csvButton = newButton(this, "compareExportCsv");
  m_figureButton = newButton(this, "compareExportFigure");
  m_repeats = new QSpinBox(this);
  m_repeats->setObjectName(QStringLiteral("compareRepeats"));
  m_repeats->setRange(1, 50);
  m_repeats->setValue(m_run->repeats());
  m_repeatsLabel = new QLabel(this);
  m_repeatsLabel->setBuddy(m_repeats);
  connect(m_repeats, &QSpinBox::valueChanged, m_run, &CompareRun::setRepeats);
  m_progress = new QProgressBar(this);
  m_progress->setObjectName(QStringLiteral("compareProgress"));
  m_progress->setTextVisible(true);
  m_status = new QLabel(this);
  m_status->setObjectName(QStringLiteral("compareStatus"));
  m_status->setWordWrap(true);
  m_table = new QTableView(this);
  m_table->setObjectName(QStringLiteral("compareTable"));
  m_table->setModel(m_model);
  m_table->verticalHeader()->hide();
  m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
  m_table->setWordWrap(false);
  // Every column as wide as its header and figures (issue #26: Smoothness was cut off), in every
  // language; the headers in two lines (the unit under the name) keep the columns narrow.
  m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  m_table->verticalHeader()->setDefaultSectionSize(m_table->fontMetrics().height() + 6);
  m_chart = new CompareChart(this);
  m_chart->setObjectName(QStringLiteral("compareChart"));
  m_chart->setMinimumWidth(460);  // two bar charts, their axes' labels apart, and the names

  m_texts.bind([this] {
    m_runButton->setText(tr("Run"));
    m_runButton->setToolTip(
        tr("Plan with every ticked planner on the current map, start and goal"));
    m_cancelButton->setText(tr("Cancel"));
    m_csvButton->setText(tr("Export table..."));
    m_figureButton->setText(tr("Export figure..."));
    m_repeatsLabel->setText(tr("Timed runs:"));
    m_repeats->setToolTip(
        tr("Each planner runs once to warm up, then this many times; the table shows the median "
           "time and the range"));
    m_planners->setToolTip(
        tr("The planners to compare; Bulldozer with the Parameters panel's "
           "values, the others with their defaults, all with fixed seeds"));
    if (m_statusMessage)
      m_status->setText(m_statusMessage());
    if (m_progressText)
      m_progress->setFormat(m_progressText());
  });

  auto* buttons = new QHBoxLayout;
  buttons->addWidget(m_runButton);
  buttons->addWidget(m_cancelButton);
  auto* repeats = new QHBoxLayout;
  repeats->addWidget(m_repeatsLabel);
  repeats->addWidget(m_repeats, 1);
  auto* exports = new QHBoxLayout;
  exports->addWidget(m_csvButton);
  exports->addWidget(m_figureButton);
  auto* left = new QVBoxLayout;
  left->addWidget(m_planners, 1);
  left->addLayout(repeats);
  left->addLayout(buttons);
  left->addWidget(m_progress);
  left->addWidget(m_status);
  left->addLayout(exports);
  auto* layout = new QHBoxLayout(this);
  layout->addLayout(left);
  layout->addWidget(new CompareViews(m_table, m_chart, this), 1);

  connect(m_runButton, &QPushButton::clicked, this, [this] { run(); });
  connect(m_cancelButton, &QPushButton::clicked, this, &ComparePanel::cancel);
  connect(m_csvButton, &QPushButton::clicked, this, &ComparePanel::exportCsvWithDialog);
  connect(m_figureButton, &QPushButton::clicked, this, &ComparePanel::exportFigureWithDialog);
  connect(m_run, &CompareRun::plannerStarted, this, &ComparePanel::onPlannerStarted);
  connect(m_run, &CompareRun::rowAdded, this, &ComparePanel::onRowAdded);
  connect(m_run, &CompareRun::finished, this, &ComparePanel::onFinished);
  connect(document, &MapDocument::cellsChanged, this, &ComparePanel::onDocumentChanged);
  connect(document, &MapDocument::startGoalChanged, this, &ComparePanel::onDocumentChanged);
  connect(document, &MapDocument::mapReplaced, this, &ComparePanel::onDocumentChanged);
  // Issue #26: the robot (and every other parameter) too: the old paths ran for another robot.
  connect(document, &MapDocument::parametersChanged, this, &ComparePanel::onDocumentChanged);
  m_progress->setRange(0, 1);
  m_progress->setValue(0);
  m_progress->setFormat(QString());
  updateButtons();
}

ComparePanel::~ComparePanel() = default;

std::vector<std::string> ComparePanel::tickedIds() const {
  std::vector<std::string> ids;
  for (int i = 0; i < m_planners->count(); ++i)
    if (m_planners->item(i)->checkState() == Qt::Checked)
      ids.push_back(m_planners->item(i)->data(kIdRole).toString().toStdString());
  return ids;
}

void ComparePanel::setTicked(const std::vector<std::string>& ids) {
  for (int i = 0; i < m_planners->count(); ++i) {
    QListWidgetItem* item = m_planners->item(i);
    const std::string id = item->data(kIdRole).toString().toStdString();
    const bool on = std::find(ids.begin(), ids.end(), id) != ids.end();
    item->setCheckState(on ? Qt::Checked : Qt::Unchecked);
  }
}

QString ComparePanel::problemWithInputs() const {
  const OccupancyGrid& map = m_document->map();
  if (map.width() <= 0 || map.height() <= 0)
    return tr("There is no map to plan on: open a map or make a new one first.");
  if (!map.isFree(m_document->start()))
    return tr("The start is outside the map or on an obstacle: drag S to a free pixel.");
  if (!map.isFree(m_document->goal()))
    return tr("The goal is outside the map or on an obstacle: drag G to a free pixel.");
  if (tickedIds().empty())
    return tr("No planner is ticked: tick at least one planner to compare.");
  return {};
}

bool ComparePanel::run() {
  if (m_run->isRunning())
    return false;
  if (const QString problem = problemWithInputs(); !problem.isEmpty()) {
    showStatus([problem] { return problem; });  // said in the language it was found in
    error(problem);
    return false;
  }
  std::vector<CompareEntry> entries;
  for (const std::string& id : tickedIds())
    if (const CompareEntry* entry = findCompareEntry(id))
      entries.push_back(*entry);
  m_model->setRows({});
  m_chart->setRows({});
  m_chart->setStale(false);
  m_canvas->clearOverlayPaths();
  m_stale = false;
  Problem base{m_document->snapshot(), m_document->start(), m_document->goal(),
               m_document->parameters()};
  m_run->start(std::move(entries), base, m_document->plannerName());
  updateButtons();
  return true;
}

void ComparePanel::cancel() {
  m_run->cancel();
}

bool ComparePanel::isRunning() const {
  return m_run->isRunning();
}

void ComparePanel::setRepeats(int repeats) {
  m_repeats->setValue(repeats);
}

int ComparePanel::repeats() const {
  return m_run->repeats();
}

const std::vector<CompareRow>& ComparePanel::rows() const {
  return m_model->rows();
}

QString ComparePanel::statusText() const {
  return m_status->text();
}

void ComparePanel::onPlannerStarted(int index, int total, const QString& label) {
  m_progress->setRange(0, total);
  m_progress->setValue(index);
  showProgressText([=] { return tr("%1 of %2: %3").arg(index + 1).arg(total).arg(label); });
  showStatus([label] { return tr("Planning with %1...").arg(label); });
}

void ComparePanel::onRowAdded(int index) {
  m_model->appendRow(m_run->rows()[static_cast<std::size_t>(index)]);
  m_table->resizeColumnsToContents();
  m_progress->setValue(index + 1);
  showOverlays();
}

void ComparePanel::onFinished(bool cancelled) {
  const int done = static_cast<int>(m_run->rows().size());
  const int ok = static_cast<int>(std::count_if(m_run->rows().begin(), m_run->rows().end(),
                                                [](const CompareRow& r) { return r.ok(); }));
  m_chart->setRows(m_run->rows());
  if (cancelled) {
    showProgressText([] { return tr("Cancelled"); });
    showStatus([done, total = m_run->total()] {
      return tr("Cancelled after %1 of %2 planners.").arg(done).arg(total);
    });
  } else {
    showProgressText([] { return tr("Done"); });
    showStatus([ok, done] { return tr("%1 of %2 planners found a path.").arg(ok).arg(done); });
  }
  if (m_stale)  // changed during the run
    showStaleStatus();
  updateButtons();
  emit runFinished(cancelled);
}

// Issue #26: the comparison no longer belongs to the map: its paths are drawn stale (greyed,
// dashed), its rows and bars greyed until it runs again, as the plan is; a map of another size holds
// none of its paths, so they go.
void ComparePanel::onDocumentChanged() {
  if (m_stale || (m_model->rows().empty() && !m_run->isRunning()))
    return;
  m_stale = true;
  m_model->setStale(true);
  m_chart->setStale(true);
  showOverlays();
  showStaleStatus();
}

void ComparePanel::showStaleStatus() {
  showStatus([] {
    return tr(
        "The map, start, goal or robot changed: the comparison is greyed until you Run "
        "again.");
  });
}

bool ComparePanel::plannedOnAnotherSize() const {
  const OccupancyGrid& map = m_document->map();
  for (const CompareRow& row : m_model->rows())
    if (const auto& planned = row.response.problem.map)
      if (planned->width() != map.width() || planned->height() != map.height())
        return true;
  return false;
}

void ComparePanel::showOverlays() {
  if (m_stale && plannedOnAnotherSize()) {
    m_canvas->clearOverlayPaths();
    return;
  }
  OverlayPaths overlays;
  for (const CompareRow& row : m_model->rows()) {
    OverlayPath overlay;
    overlay.label = compareEntryLabel(row.entry);
    if (!row.ok())
      overlay.label += QStringLiteral(": ") + compareStatusText(row.result().status);
    overlay.colour = row.colour;
    overlay.style = row.style;
    if (row.ok())
      overlay.path = row.result().path;
    overlay.trap = row.result().trap;
    overlay.stale = m_stale;
    overlays.push_back(std::move(overlay));
  }
  m_canvas->setOverlayPaths(std::move(overlays));
}

void ComparePanel::updateButtons() {
  const bool running = m_run->isRunning();
  m_runButton->setEnabled(!running);
  m_cancelButton->setEnabled(running);
  m_planners->setEnabled(!running);
  m_repeats->setEnabled(!running);
  const bool haveRows = !running && !m_model->rows().empty();
  m_csvButton->setEnabled(haveRows);
  m_figureButton->setEnabled(haveRows);
}

bool ComparePanel::exportCsv(const QString& file) {
  if (const QString problem = saveCompareCsv(m_model->rows(), file); !problem.isEmpty()) {
    error(problem);
    return false;
  }
  return true;
}

bool ComparePanel::exportFigure(const QString& file) {
  if (const QString problem = exportCompareFigure(*m_canvas, *m_chart, file); !problem.isEmpty()) {
    error(tr("Cannot export %1: %2").arg(file, problem));
    return false;
  }
  return true;
}

void ComparePanel::exportCsvWithDialog() {
  const QString dir = m_lastDirectory.isEmpty() ? QDir::homePath() : m_lastDirectory;
  const QString file = QFileDialog::getSaveFileName(this, tr("Export Comparison Table"),
                                                    dir + QStringLiteral("/comparison.csv"),
                                                    tr("CSV table (*.csv)"));
  if (file.isEmpty())
    return;
  m_lastDirectory = QFileInfo(file).absolutePath();
  exportCsv(file);
}

void ComparePanel::exportFigureWithDialog() {
  const QString dir = m_lastDirectory.isEmpty() ? QDir::homePath() : m_lastDirectory;
  const QString file =
      QFileDialog::getSaveFileName(this, tr("Export Comparison Figure"),
                                   dir + QStringLiteral("/comparison.png"), figureFileFilter());
  if (file.isEmpty())
    return;
  m_lastDirectory = QFileInfo(file).absolutePath();
  exportFigure(file);
}

void ComparePanel::error(const QString& text) {
  m_prompter->showError(this, tr("Compare planners"), text);
}

void ComparePanel::showStatus(std::function<QString()> message) {
  m_statusMessage = std::move(message);
  m_status->setText(m_statusMessage());
}

void ComparePanel::showProgressText(std::function<QString()> text) {
  m_progressText = std::move(text);
  m_progress->setFormat(m_progressText());
}

void ComparePanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) {
    m_texts.retranslate();
    if (!m_model->rows().empty() && !m_run->isRunning())
      showOverlays();  // the legend's labels in the new language
  }
  QWidget::changeEvent(event);
}

}  // namespace bd
