// SPDX-License-Identifier: MIT
// The per-stage timings of one run (Result::timings lists every stage being run, 0 when skipped)
// and the progress report after each stage ("k of n done"), kept by runStages (stages.h).
#pragma once

#include <chrono>
#include <span>

#include "planner/core/planner.h"
#include "planner/core/stop_condition.h"

namespace bd {

struct Stage;

class PhaseTimer {
 public:
  // Lists every stage of `stages` in `result.timings`, in order.
  PhaseTimer(Result& result, const StopCondition& stop, std::span<const Stage> stages);
  // Adds the time since the last call (or construction) to stage k of the list and, when
  // `report`, reports it done.
  void lap(std::size_t k, bool report);
  void finish();  // result.totalMs

 private:
  using Clock = std::chrono::steady_clock;
  Result& m_result;
  const StopCondition& m_stop;
  std::size_t m_stageCount = 0;
  Clock::time_point m_start = Clock::now();
  Clock::time_point m_last = m_start;
};

}  // namespace bd
