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
  const CompareEntry& entry = m_entries[index];
  Problem problem = m_base;
  const std::unique_ptr<Planner> planner = m_factory(entry.plannerName);
  const ParameterSpecs specs = planner ? planner->parameters() : ParameterSpecs{};
  problem.parameters = compareParameters(entry, specs, m_documentPlanner, m_base.parameters);
  emit plannerStarted(static_cast<int>(index), total(), compareEntryLabel(entry));
  m_controller->request(entry.plannerName, std::move(problem));
}

void CompareRun::onResult(const PlanResponse& response) {
  if (!m_running)
    return;
  const int index = static_cast<int>(m_rows.size());
  m_rows.push_back(
      makeCompareRow(m_entries[static_cast<std::size_t>(index)], response, *m_clearance, index));
  emit rowAdded(index);
  startNext();
}

}  // namespace bd
