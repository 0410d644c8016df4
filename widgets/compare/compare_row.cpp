// SPDX-License-Identifier: MIT
#include "widgets/compare/compare_row.h"

#include <QCoreApplication>
#include <algorithm>

#include "widgets/compare/compare_palette.h"

namespace bd {

namespace {

// The translators' context of this file's texts (lupdate reads the macro's argument; a tr() of a
// free function would file them under the namespace).
struct Text {
  Q_DECLARE_TR_FUNCTIONS(CompareRow)
};

}  // namespace

CompareRow makeCompareRow(const CompareEntry& entry, const PlanResponse& response,
                          const ClearanceField& clearance, int index) {
  CompareRow row;
  row.entry = entry;
  row.response = response;
  const int colour = compareEntryIndex(entry) >= 0 ? compareEntryIndex(entry) : index;
  row.colour = comparePathColour(colour);
  row.style = comparePathStyle(colour);
  if (response.problem.map && response.result.path.size() >= 2)
    row.metrics = computePathMetrics(*response.problem.map, clearance, response.result.path);
  return row;
}

double runTimeMs(const PlanResponse& response) {
  return response.result.totalMs > 0 ? response.result.totalMs : response.wallMs;
}

double CompareRow::timeMs() const {
  if (runMs.empty())
    return response.result.totalMs;
  std::vector<double> sorted = runMs;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t n = sorted.size();
  return n % 2 == 1 ? sorted[n / 2] : (sorted[n / 2 - 1] + sorted[n / 2]) / 2.0;
}

double CompareRow::minMs() const {
  return runMs.empty() ? timeMs() : *std::min_element(runMs.begin(), runMs.end());
}

double CompareRow::maxMs() const {
  return runMs.empty() ? timeMs() : *std::max_element(runMs.begin(), runMs.end());
}

QString compareStatusText(PlanStatus status) {
  switch (status) {
    case PlanStatus::Success:
      return Text::tr("Success");
    case PlanStatus::NoPath:
      return Text::tr("No path");
    case PlanStatus::StartInvalid:
      return Text::tr("Start invalid");
    case PlanStatus::GoalInvalid:
      return Text::tr("Goal invalid");
    case PlanStatus::LocalMinimum:
      return Text::tr("Trapped");
    case PlanStatus::TooNarrow:
      return Text::tr("Too narrow");
    case PlanStatus::Timeout:
      return Text::tr("Timed out");
    case PlanStatus::Cancelled:
      return Text::tr("Cancelled");
    case PlanStatus::InvalidParameters:
      return Text::tr("Invalid parameters");
  }
  return {};
}

}  // namespace bd
