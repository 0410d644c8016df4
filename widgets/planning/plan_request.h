// SPDX-License-Identifier: MIT
// The value types that travel between the GUI thread and the planning worker.
#pragma once

#include <QMetaType>
#include <memory>
#include <optional>
#include <string>

#include "planner/blocks/block_grid.h"
#include "planner/core/grid2d.h"
#include "planner/field/potential_field.h"
#include "planner/fill/fill.h"
#include "planner/bulldozer/construction_record.h"
#include "planner/core/planner.h"

namespace bd {

struct PlanRequest {
  quint64 id = 0;  // increasing; the controller shows only the newest request's result
  std::string plannerName;
  Problem problem;
  // A Bulldozer run records how it built the path (FieldSnapshot::construction).
  bool record = false;
};

// What a field-based planner built, for the status bar's readout under the cursor.
struct FieldSnapshot {
  GoalField potential;  // at pixel centres, on demand (potential.full(): every pixel)
  BlockGrid blocks;     // block means before the fill
  // fill.values after the fill (index id - 1), fill.trace step by step (the Fill dock), the
  // unreachable blocks, fill.cycle where the literal ramp stopped, if it cycled.
  FillResult fill;
  std::optional<ConstructionRecord> construction;  // when the request asked to record
};

struct PlanResponse {
  quint64 id = 0;
  std::string plannerName;
  Problem problem;  // what was planned, so the view can tell a stale result apart
  Result result;
  double wallMs = 0.0;                         // measured around solve() by the worker
  std::shared_ptr<const FieldSnapshot> field;  // Bulldozer only; null otherwise
};

}  // namespace bd

Q_DECLARE_METATYPE(bd::PlanRequest)
Q_DECLARE_METATYPE(bd::PlanResponse)
