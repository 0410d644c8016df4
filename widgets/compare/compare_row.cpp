// SPDX-License-Identifier: MIT
#include "widgets/compare/compare_row.h"

#include <QCoreApplication>

#include "widgets/compare/compare_palette.h"

namespace bd {

CompareRow makeCompareRow(const CompareEntry& entry, const PlanResponse& response,
                          const ClearanceField& clearance, int index) {
  CompareRow row;
  row.entry = entry;
  row.response = response;
  row.colour = comparePathColour(index);
  row.style = comparePathStyle(index);
  if (response.problem.map && response.result.path.size() >= 2)
    row.metrics = computePathMetrics(*response.problem.map, clearance, response.result.path);
  return row;
}

QString compareStatusText(PlanStatus status) {
  const auto tr = [](const char* text) { return QCoreApplication::translate("CompareRow", text); };
  switch (status) {
    case PlanStatus::Success:
      return tr("Success");
    case PlanStatus::NoPath:
      return tr("No path");
    case PlanStatus::StartInvalid:
      return tr("Start invalid");
    case PlanStatus::GoalInvalid:
      return tr("Goal invalid");
    case PlanStatus::LocalMinimum:
      return tr("Trapped");
    case PlanStatus::TooNarrow:
      return tr("Too narrow");
    case PlanStatus::Timeout:
      return tr("Timed out");
    case PlanStatus::Cancelled:
      return tr("Cancelled");
    case PlanStatus::InvalidParameters:
      return tr("Invalid parameters");
  }
  return {};
}

}  // namespace bd
