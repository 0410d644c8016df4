// SPDX-License-Identifier: MIT
// One planner's line in a comparison: what ran, the worker's response (its Result) and the path's
// metrics (planner/paths/path_metrics.h), measured once when the plan comes back.
#pragma once

#include <QColor>
#include <QString>
#include <vector>

#include "planner/paths/path_metrics.h"
#include "widgets/compare/compare_entry.h"
#include "widgets/planning/plan_request.h"

namespace bd {

struct CompareRow {
  CompareEntry entry;
  PlanResponse response;
  PathMetrics metrics;  // of response.result.path; all zero when there is no path
  QColor colour;        // the path's colour on the canvas and in the chart
  Qt::PenStyle style = Qt::SolidLine;

  const Result& result() const { return response.result; }
  bool ok() const { return response.result.ok(); }
};

// The row of `response`, coloured as the `index`-th path of the comparison. `clearance` is the
// problem's map's ClearanceField (one per comparison: the rows share the map).
CompareRow makeCompareRow(const CompareEntry& entry, const PlanResponse& response,
                          const ClearanceField& clearance, int index);

// "Success", "Trapped", "No path", "Cancelled", ... (short, translated: the table's Status column).
QString compareStatusText(PlanStatus status);

}  // namespace bd
