// SPDX-License-Identifier: MIT
// Runs plans in a worker thread so the GUI never waits. At most one plan runs; a new request
// cancels the running one (through its StopCondition) and replaces any queued one: the newest
// request wins. Everything here runs in the GUI thread, so no locks: requests and results cross
// through the two threads' inboxes.
#pragma once

#include <QObject>
#include <optional>

#include "widgets/planning/plan_worker.h"
#include "widgets/threading/thread_inbox.h"
#include "widgets/threading/worker_thread.h"

namespace bd {

class PlanController : public QObject {
  Q_OBJECT

 public:
  explicit PlanController(PlanWorker::Factory factory = {}, QObject* parent = nullptr);
  ~PlanController() override;

  // Queues a plan of `problem`; returns its id.
  quint64 request(const std::string& plannerName, Problem problem);
  void cancel();  // cancels the running and the queued plan
  // The next requests ask a Bulldozer run to record how it built the path (Problem::record):
  // on while the Fill dock is shown.
  void setRecording(bool on) { m_record = on; }
  bool isRecording() const { return m_record; }
  bool isBusy() const { return m_running.has_value(); }
  quint64 latestId() const { return m_nextId - 1; }
  // Plans finished (shown or superseded) since construction: for the re-plan rate.
  quint64 completedCount() const { return m_completed; }

 signals:
  void started(quint64 id);
  // The newest request's result (also when it failed or was cancelled by the user).
  void resultReady(const bd::PlanResponse& response);
  void busyChanged(bool busy);
  // The running plan's progress (queued from the worker; a superseded plan's is dropped).
  void progressChanged(quint64 id, int done, int total, const QString& phase);

 private:
  void dispatch(PlanRequest request);
  void onFinished(const PlanResponse& response);

  ThreadInbox m_inbox;  // this (the GUI) thread's: the worker's results come here
  WorkerThread m_thread{QStringLiteral("planner")};  // ends (destroyed) before m_inbox
  PlanWorker* m_worker;  // lives and is deleted in m_thread; requests are posted to it
  quint64 m_nextId = 1;
  quint64 m_completed = 0;
  std::optional<StopCondition> m_running;
  quint64 m_runningId = 0;
  std::optional<PlanRequest> m_queued;
  bool m_busyShown = false;
  bool m_record = false;
};

}  // namespace bd
