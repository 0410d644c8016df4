// SPDX-License-Identifier: MIT
// TrackingPanel: the simulation: run() here and waits, start() in the worker thread with only the
// newest run's outcome shown; the outcome drawn, or why it could not be made.
#include <QMessageBox>
#include <utility>

#include "planner/core/input_error.h"
#include "widgets/tracking/tracking_panel_ui.h"

namespace bd {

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

void TrackingPanel::onRunClicked() {
  if (!hasProblem()) {
    QMessageBox::warning(this, tr("Tracking"), tr("There is no path to follow: plan one first."));
    return;
  }
  m_userRun = true;
  start();
}

}  // namespace bd
