// SPDX-License-Identifier: MIT
// Lives in the planning thread: keeps one planner instance per name (planners cache per map) and
// answers each request with a PlanResponse through a typed signal, and forwards the planner's
// progress (phase k of n, through the StopCondition's observer) as it goes.
#pragma once

#include <QObject>
#include <map>
#include <memory>

#include "planner/core/planner.h"
#include "widgets/planning/plan_request.h"

namespace bd {

class PlanWorker : public QObject {
  Q_OBJECT

 public:
  // Tests pass their own factory (a fake planner); the default uses the registry.
  using Factory = std::function<std::unique_ptr<Planner>(const std::string&)>;
  explicit PlanWorker(Factory factory = {}, QObject* parent = nullptr);

 public slots:
  void plan(const bd::PlanRequest& request, const bd::StopCondition& stop);

 signals:
  void finished(const bd::PlanResponse& response);
  // Emitted in the worker's thread while request `id` runs: `done` of `total` phases, the last
  // one finished named `phase` (the planner's own name for it).
  void progressed(quint64 id, int done, int total, const QString& phase);

 private:
  Factory m_factory;
  std::map<std::string, std::unique_ptr<Planner>> m_planners;
};

}  // namespace bd

Q_DECLARE_METATYPE(bd::StopCondition)
