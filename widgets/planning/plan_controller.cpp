// SPDX-License-Identifier: MIT
#include "widgets/planning/plan_controller.h"

namespace bd {

PlanController::PlanController(PlanWorker::Factory factory, QObject* parent)
    : QObject(parent), m_worker(new PlanWorker(std::move(factory))) {
  qRegisterMetaType<bd::PlanResponse>();
  m_thread.adopt(m_worker);
  m_inbox.relay(m_worker, &PlanWorker::finished,
                [this](const PlanResponse& response) { onFinished(response); });
  m_inbox.relay(m_worker, &PlanWorker::progressed,
                [this](quint64 id, int done, int total, const QString& phase) {
                  if (m_running && id == m_runningId && id == latestId())
                    emit progressChanged(id, done, total, phase);
                });
}

PlanController::~PlanController() {
  cancel();  // m_thread's end waits for the running plan, stopped now
}

quint64 PlanController::request(const std::string& plannerName, Problem problem) {
  PlanRequest request{m_nextId++, plannerName, std::move(problem)};
  request.problem.record = m_record;
  const quint64 id = request.id;
  if (m_running) {
    m_running->cancel();  // the newest wins: stop the running plan, replace the queued one
    m_queued = std::move(request);
  } else {
    dispatch(std::move(request));
  }
  return id;
}

void PlanController::cancel() {
  m_queued.reset();
  if (m_running) {
    m_running->cancel();
  }
}

void PlanController::dispatch(PlanRequest request) {
  m_running = StopCondition();
  const StopCondition stop = *m_running;
  const quint64 id = request.id;
  m_runningId = id;
  m_thread.post(
      [worker = m_worker, request = std::move(request), stop] { worker->plan(request, stop); });
  emit started(id);
  if (!m_busyShown) {
    m_busyShown = true;
    emit busyChanged(true);
  }
}

void PlanController::onFinished(const PlanResponse& response) {
  ++m_completed;
  m_running.reset();
  const bool newest = response.id == latestId();
  if (m_queued) {
    PlanRequest next = std::move(*m_queued);
    m_queued.reset();
    dispatch(std::move(next));
  } else {
    m_busyShown = false;
    emit busyChanged(false);
  }
  // A superseded plan is dropped; the newest one is shown even when the user cancelled it.
  if (newest)
    emit resultReady(response);
}

}  // namespace bd
