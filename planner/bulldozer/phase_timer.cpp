// SPDX-License-Identifier: MIT
#include "planner/bulldozer/phase_timer.h"

#include "planner/bulldozer/stages.h"

namespace bd {
namespace {

double msBetween(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

}  // namespace

PhaseTimer::PhaseTimer(Result& result, const StopCondition& stop, std::span<const Stage> stages)
    : m_result(result), m_stop(stop), m_stageCount(stages.size()) {
  for (const Stage& stage : stages)
    m_result.timings.push_back({stage.name, 0.0});
}

void PhaseTimer::lap(std::size_t k, bool report) {
  const auto now = Clock::now();
  m_result.timings[k].ms += msBetween(m_last, now);
  if (report)
    m_stop.reportProgress({static_cast<int>(k) + 1, static_cast<int>(m_stageCount),
                           m_result.timings[k].phase});
  m_last = now;
}

void PhaseTimer::finish() {
  m_result.totalMs = msBetween(m_start, Clock::now());
}

}  // namespace bd
