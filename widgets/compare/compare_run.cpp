// SPDX-License-Identifier: MIT
#include "widgets/compare/compare_run.h"

#include "planner/registry/planner_registry.h"
#include "widgets/planning/plan_controller.h"

namespace bd {

CompareRun::CompareRun(PlanWorker::Factory factory, QObject* parent)
    : QObject(parent),
      m_factory(factory ? std::move(factory) : PlanWorker::Factory(&makePlanner)),
      m_controller(std::make_unique<PlanController>(m_factory)) {
  connect(m_controller.get(), &PlanController::resultReady, this, &CompareRun::onResult);
}

CompareRun::~CompareRun() = default;

void CompareRun::start(std::vector<CompareEntry> entries, const Problem& base,
                       const std::string& documentPlanner) {
  if (m_running)
    return;
  m_entries = std::move(entries);
  m_rows.clear();
  m_base = base;
  m_documentPlanner = documentPlanner;
  m_clearance.emplace(m_base.map ? *m_base.map : OccupancyGrid());
  m_cancelled = false;
  m_runsPerEntry = m_repeats > 1 ? m_repeats + 1 : 1;
  m_running = true;
  startNext();
}

void CompareRun::cancel() {
  if (!m_running)
    return;
  m_cancelled = true;
  m_controller->cancel();
}

void CompareRun::startNext() {
  const std::size_t index = m_rows.size();
  if (m_cancelled || index >= m_entries.size()) {
    m_running = false;
    emit finished(m_cancelled);
    return;
  }
  m_run = 0;
  m_timed.reset();
  m_runMs.clear();
  emit plannerStarted(static_cast<int>(index), total(), compareEntryLabel(m_entries[index]));
  requestRun();
}

void CompareRun::requestRun() {
  const CompareEntry& entry = m_entries[m_rows.size()];
  Problem problem = m_base;
  const std::unique_ptr<Planner> planner = m_factory(entry.plannerName);
  const ParameterSpecs specs = planner ? planner->parameters() : ParameterSpecs{};
  problem.parameters = compareParameters(entry, specs, m_documentPlanner, m_base.parameters);
  m_controller->request(entry.plannerName, std::move(problem));
}

// A run is back: the warm-up's result is dropped, a timed one's time kept; the row is added after
// the last run, or at once when a run was cancelled (the row says Cancelled, never a success).
void CompareRun::onResult(const PlanResponse& response) {
  if (!m_running)
    return;
  const bool warmUp = runsPerEntry() > 1 && m_run == 0;
  ++m_run;
  const bool cancelled = response.result.status == PlanStatus::Cancelled;
  if (!warmUp || cancelled) {
    if (!m_timed || cancelled)
      m_timed = response;
    m_runMs.push_back(runTimeMs(response));
  }
  if (!cancelled && !m_cancelled && m_run < runsPerEntry()) {
    requestRun();
    return;
  }
  if (!m_timed)  // cancelled by the user after the warm-up came back
    m_timed = response;
  const int index = static_cast<int>(m_rows.size());
  CompareRow row =
      makeCompareRow(m_entries[static_cast<std::size_t>(index)], *m_timed, *m_clearance, index);
  if (runsPerEntry() > 1)
    row.runMs = m_runMs;
  m_rows.push_back(std::move(row));
  emit rowAdded(index);
  startNext();
}

}  // namespace bd
