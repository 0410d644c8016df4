// SPDX-License-Identifier: MIT
#include "widgets/planning/plan_worker.h"

#include <chrono>
#include <exception>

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
      response.result = planner->solve(request.problem, observed);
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

}  // namespace bd
