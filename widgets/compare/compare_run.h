// SPDX-License-Identifier: MIT
// Runs the ticked planners one after another on one problem, off the GUI thread: each plan goes
// through a PlanController (its worker thread, its StopCondition), the next starts when the last
// one's result is back. With repeats above 1 each planner runs once to warm up (its map caches,
// the CPU's) and then `repeats` times, timed; the row keeps the first timed run's result and every
// timed run's time. Cancel stops the running plan; the planners not yet started never run, and
// the one stopped comes back as Cancelled (never as a success it did not finish).
#pragma once

#include <QObject>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planner/paths/clearance.h"
#include "widgets/compare/compare_row.h"
#include "widgets/planning/plan_worker.h"

namespace bd {

class PlanController;

class CompareRun : public QObject {
  Q_OBJECT

 public:
  // Tests pass their own factory; the default is the planner registry.
  explicit CompareRun(PlanWorker::Factory factory = {}, QObject* parent = nullptr);
  ~CompareRun() override;

  // Plans `entries` in order on `base` (its map, start and goal; its parameters are the
  // document's, read through compareParameters with `documentPlanner`). Replaces earlier rows.
  // Ignored while a run is going on.
  void start(std::vector<CompareEntry> entries, const Problem& base,
             const std::string& documentPlanner);
  void cancel();
  // Timed runs per planner (1: one run, no warm-up); applies from the next start(). At least 1.
  void setRepeats(int repeats) { m_repeats = repeats < 1 ? 1 : repeats; }
  int repeats() const { return m_repeats; }
  bool isRunning() const { return m_running; }
  bool wasCancelled() const { return m_cancelled; }
  int total() const { return static_cast<int>(m_entries.size()); }
  const std::vector<CompareRow>& rows() const { return m_rows; }
  // The problem every row planned (its map, start and goal).
  const Problem& problem() const { return m_base; }

 signals:
  // Planner `index` (0-based) of `total` has started; `label` names it.
  void plannerStarted(int index, int total, const QString& label);
  void rowAdded(int index);
  void finished(bool cancelled);

 private:
  void startNext();
  void requestRun();  // the current entry's next run
  void onResult(const PlanResponse& response);
  int runsPerEntry() const { return m_runsPerEntry; }

  PlanWorker::Factory m_factory;
  std::unique_ptr<PlanController> m_controller;
  std::vector<CompareEntry> m_entries;
  std::vector<CompareRow> m_rows;
  Problem m_base;
  std::string m_documentPlanner;
  std::optional<ClearanceField> m_clearance;
  int m_repeats = 5;
  int m_runsPerEntry = 1;                 // of the run going on: the warm-up and the timed ones
  int m_run = 0;                        // the current entry's runs so far
  std::optional<PlanResponse> m_timed;  // its first timed run's response
  std::vector<double> m_runMs;          // its timed runs' times
  bool m_running = false;
  bool m_cancelled = false;
};

}  // namespace bd
