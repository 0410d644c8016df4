// SPDX-License-Identifier: MIT
// The value types that travel between the GUI thread and the planning worker.
#pragma once

#include <QMetaType>
#include <memory>
#include <optional>
#include <string>

#include "planner/bulldozer/artifacts.h"
#include "planner/core/planner.h"

namespace bd {

struct PlanRequest {
  quint64 id = 0;  // increasing; the controller shows only the newest request's result
  std::string plannerName;
  Problem problem;  // problem.record: a Bulldozer run records how it built the path
};

struct PlanResponse {
  quint64 id = 0;
  std::string plannerName;
  Problem problem;  // what was planned, so the view can tell a stale result apart
  Result result;       // result.artifacts: what a Bulldozer run built (the Fill dock, the read-out)
  double wallMs = 0.0;  // measured around solve() by the worker
};

}  // namespace bd

Q_DECLARE_METATYPE(bd::PlanRequest)
Q_DECLARE_METATYPE(bd::PlanResponse)
