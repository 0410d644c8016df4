// SPDX-License-Identifier: MIT
// A planner for the widget tests: a straight line from start to goal, NoPath when the segment's
// sampled cells hit an obstacle, and optionally slow (it waits for its stop condition), so tests
// can check coalescing and cancelling without depending on the real planners.
#pragma once

#include <atomic>
#include <chrono>
#include <thread>

#include "planner/core/planner.h"

namespace bd::test {

class FakePlanner : public Planner {
 public:
  explicit FakePlanner(std::chrono::milliseconds delay = std::chrono::milliseconds(0))
      : m_delay(delay) {}
  std::string name() const override { return "fake"; }
  std::string description() const override { return "straight line (tests only)"; }
  ParameterSpecs parameters() const override {
    return {{"block", ParameterSpec::Type::Int, 2, 50, "10", {}, "block size"}};
  }
  Result solve(const Problem& problem, const StopCondition& stop) override {
    Result result;
    const auto until = std::chrono::steady_clock::now() + m_delay;
    while (std::chrono::steady_clock::now() < until) {
      if (stop.shouldStop()) {
        result.status = PlanStatus::Cancelled;
        return result;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    if (!problem.map->isFree(problem.start)) {
      result.status = PlanStatus::StartInvalid;
      return result;
    }
    const int steps = 200;
    for (int i = 0; i <= steps; ++i) {
      const Point2 p = problem.start + (problem.goal - problem.start) * (double(i) / steps);
      if (!problem.map->isFree(p)) {
        result.status = PlanStatus::NoPath;
        result.message = "the straight line is blocked";
        return result;
      }
    }
    result.status = PlanStatus::Success;
    result.path = {problem.start, problem.goal};
    result.segmentKinds = {SegmentKind::Straight};
    return result;
  }

 private:
  std::chrono::milliseconds m_delay;
};

}  // namespace bd::test
