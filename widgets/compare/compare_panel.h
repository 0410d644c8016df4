// SPDX-License-Identifier: MIT
// The Compare dock's contents: tick planners, Run them on the document's map, start and goal in a
// worker (CompareRun), watch the progress (planner k of n) and Cancel; then every path on the
// canvas in its colour with a legend, a table of the figures and a bar chart of length and time;
// export the table as CSV and the map with the chart as PNG, SVG or PDF.
#pragma once

#include <QStringList>
#include <QWidget>
#include <string>
#include <vector>

#include "widgets/compare/compare_row.h"
#include "widgets/common/retranslator.h"
#include "widgets/planning/plan_worker.h"

class QLabel;
class QListWidget;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableView;

namespace bd {

class CompareChart;
class CompareRun;
class CompareTableModel;
class MapCanvas;
class MapDocument;
class Prompter;

class ComparePanel : public QWidget {
  Q_OBJECT

 public:
  // `prompter` shows the errors (nullptr: message boxes); `factory` makes the planners (empty: the
  // registry).
  ComparePanel(MapDocument* document, MapCanvas* canvas, Prompter* prompter,
               PlanWorker::Factory factory = {}, QWidget* parent = nullptr);
  ~ComparePanel() override;

  // The ticked entries' ids, in the dock's order.
  std::vector<std::string> tickedIds() const;
  void setTicked(const std::vector<std::string>& ids);

  // Starts the comparison; false (the reason shown through the prompter and in the status line)
  // when there is no map, the start or goal is not on a free pixel, or nothing is ticked.
  bool run();
  void cancel();
  bool isRunning() const;
  // Timed runs per planner after one warm-up run (1: a single run); default 5.
  void setRepeats(int repeats);
  int repeats() const;

  const std::vector<CompareRow>& rows() const;
  CompareTableModel* tableModel() const { return m_model; }
  CompareChart* chart() const { return m_chart; }
  QString statusText() const;

  // false after an error through the prompter (the old file, if any, is kept).
  bool exportCsv(const QString& file);
  bool exportFigure(const QString& file);

 signals:
  void runFinished(bool cancelled);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  QString problemWithInputs() const;  // empty when a run can start
  void onPlannerStarted(int index, int total, const QString& label);
  void onRowAdded(int index);
  void onFinished(bool cancelled);
  void onDocumentChanged();
  void showOverlays();
  bool plannedOnAnotherSize() const;  // the rows were planned on a map of another size
  void showStaleStatus();
  void updateButtons();
  void exportCsvWithDialog();
  void exportFigureWithDialog();
  void error(const QString& text);
  // The status line and the progress bar's text, kept as what makes them, so that a language
  // change says them again in the new language.
  void showStatus(std::function<QString()> message);
  void showProgressText(std::function<QString()> text);

  MapDocument* m_document;
  MapCanvas* m_canvas;
  Prompter* m_prompter;
  std::unique_ptr<Prompter> m_ownPrompter;
  Retranslator m_texts;
  CompareRun* m_run = nullptr;
  CompareTableModel* m_model = nullptr;
  CompareChart* m_chart = nullptr;
  QListWidget* m_planners = nullptr;
  QPushButton* m_runButton = nullptr;
  QPushButton* m_cancelButton = nullptr;
  QPushButton* m_csvButton = nullptr;
  QPushButton* m_figureButton = nullptr;
  QSpinBox* m_repeats = nullptr;
  QLabel* m_repeatsLabel = nullptr;
  QProgressBar* m_progress = nullptr;
  QLabel* m_status = nullptr;
  std::function<QString()> m_statusMessage;
  std::function<QString()> m_progressText;
  QTableView* m_table = nullptr;
  QString m_lastDirectory;
  bool m_stale = false;  // the map, start, goal or parameters changed since the rows were planned
};

}  // namespace bd
