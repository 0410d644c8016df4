// SPDX-License-Identifier: MIT
// The per-stage timings of one run (Result::timings lists every stage, 0 when skipped) and the
// progress report after each stage ("k of 8 done").
#pragma once

#include <chrono>

#include "planner/core/planner.h"
#include "planner/core/stop_condition.h"

namespace bd {

class PhaseTimer {
 public:
  // Lists every stage of kBulldozerStages in `result.timings`.
  PhaseTimer(Result& result, const StopCondition& stop);
  // Adds the time since the last call (or construction) to `stage`, reports it done.
  void lap(const char* stage);
  void finish();  // result.totalMs

 private:
  using Clock = std::chrono::steady_clock;
  Result& m_result;
  const StopCondition& m_stop;
  Clock::time_point m_start = Clock::now();
  Clock::time_point m_last = m_start;
};

}  // namespace bd
