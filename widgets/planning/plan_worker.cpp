// SPDX-License-Identifier: MIT
#include "widgets/planning/plan_worker.h"

#include <chrono>
#include <exception>

#include "planner/bulldozer/bulldozer_planner.h"
#include "planner/registry/planner_registry.h"

namespace bd {

PlanWorker::PlanWorker(Factory factory, QObject* parent)
    : QObject(parent), m_factory(factory ? std::move(factory) : Factory(&makePlanner)) {}

void PlanWorker::plan(const PlanRequest& request, const StopCondition& stop) {
  PlanResponse response;
  response.id = request.id;
  response.plannerName = request.plannerName;
  response.problem = request.problem;
  auto& planner = m_planners[request.plannerName];
  if (!planner)
    planner = m_factory(request.plannerName);
  const auto begin = std::chrono::steady_clock::now();
  if (!planner) {
    response.result.status = PlanStatus::InvalidParameters;
    response.result.message = "unknown planner '" + request.plannerName + "'";
  } else if (stop.shouldStop()) {
    response.result.status = PlanStatus::Cancelled;
    response.result.message = "cancelled before it started";
  } else {
    try {
      StopCondition observed = stop;
      observed.setProgressObserver([this, id = request.id](const PlanProgress& p) {
        emit progressed(id, p.done, p.total, QString::fromStdString(p.phase));
      });
      auto* bulldozer = dynamic_cast<BulldozerPlanner*>(planner.get());
      if (bulldozer)
        bulldozer->setRecording(request.record);
      response.result = planner->solve(request.problem, observed);
      if (bulldozer)
        if (const BulldozerArtifacts* a = bulldozer->lastArtifacts())
          response.field = fieldSnapshotOf(*a);
    } catch (const std::exception& e) {
      response.result = Result{};
      response.result.status = PlanStatus::InvalidParameters;
      response.result.message = e.what();
    }
  }
  response.wallMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
  emit finished(response);
}

std::shared_ptr<const FieldSnapshot> fieldSnapshotOf(const BulldozerArtifacts& a) {
  return std::make_shared<const FieldSnapshot>(
      FieldSnapshot{a.field, a.blocks, a.fill, a.construction});
}

}  // namespace bd
