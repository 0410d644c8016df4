// SPDX-License-Identifier: MIT
// One planner's line in a comparison: what ran, the worker's response (its Result), the path's
// metrics (planner/paths/path_metrics.h), measured once when the plan comes back, and the times
// of its timed runs (issue #26: one run's time varies 2-3x; the first planner pays the map cache).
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
  // ms, each timed run's (the planner's own time, else the worker's), the warm-up not among them;
  // empty: the response's alone.
  std::vector<double> runMs;

  const Result& result() const { return response.result; }
  bool ok() const { return response.result.ok(); }
  // The median of the timed runs, their least and greatest, and how many there were.
  double timeMs() const;
  double minMs() const;
  double maxMs() const;
  int runs() const { return runMs.empty() ? 1 : static_cast<int>(runMs.size()); }
};

// A run's time: the planner's own (Result::totalMs), else the worker's wall time.
double runTimeMs(const PlanResponse& response);

// The row of `response`, in its entry's colour (compare_palette.h; an entry not in the dock's list
// takes the `index`-th). `clearance` is the problem's map's ClearanceField (one per comparison:
// the rows share the map).
CompareRow makeCompareRow(const CompareEntry& entry, const PlanResponse& response,
                          const ClearanceField& clearance, int index);

// "Success", "Trapped", "No path", "Cancelled", ... (short, translated: the table's Status column).
QString compareStatusText(PlanStatus status);

}  // namespace bd
