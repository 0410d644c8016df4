// SPDX-License-Identifier: MIT
#include "planner/core/planner.h"

namespace bd {

const char* toString(PlanStatus status) {
  switch (status) {
    case PlanStatus::Success: return "Success";
    case PlanStatus::NoPath: return "NoPath";
    case PlanStatus::StartInvalid: return "StartInvalid";
    case PlanStatus::GoalInvalid: return "GoalInvalid";
    case PlanStatus::LocalMinimum: return "LocalMinimum";
    case PlanStatus::TooNarrow: return "TooNarrow";
    case PlanStatus::Timeout: return "Timeout";
    case PlanStatus::Cancelled: return "Cancelled";
    case PlanStatus::InvalidParameters: return "InvalidParameters";
  }
  return "Unknown";
}

double Result::phaseMs(const std::string& phase) const {
  for (const PhaseTiming& t : timings)
    if (t.phase == phase)
      return t.ms;
  return 0.0;
}

}  // namespace bd
