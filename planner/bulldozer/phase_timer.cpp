// SPDX-License-Identifier: MIT
#include "planner/bulldozer/phase_timer.h"

#include <iterator>

#include "planner/bulldozer/stages.h"

namespace bd {
namespace {

double msBetween(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

}  // namespace

PhaseTimer::PhaseTimer(Result& result, const StopCondition& stop) : m_result(result), m_stop(stop) {
  for (const Stage& stage : kBulldozerStages)
    m_result.timings.push_back({stage.name, 0.0});
}

void PhaseTimer::lap(const char* stage) {
  const auto now = Clock::now();
  for (std::size_t k = 0; k < m_result.timings.size(); ++k)
    if (m_result.timings[k].phase == stage) {
      m_result.timings[k].ms += msBetween(m_last, now);
      m_stop.reportProgress(
          {static_cast<int>(k) + 1, static_cast<int>(std::size(kBulldozerStages)), stage});
    }
  m_last = now;
}

void PhaseTimer::finish() {
  m_result.totalMs = msBetween(m_start, Clock::now());
}

}  // namespace bd
