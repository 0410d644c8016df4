// SPDX-License-Identifier: MIT
// Timing one planner on one problem: a first (cold) run, then N warm runs on the same instance,
// seeds S, S+1, ... for planners that take a seed. Time is wall-clock around solve(), in one
// process; medians and 95th percentiles are quoted.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planner/core/planner.h"

namespace bd::cli {

struct BenchSettings {
  int runs = 5;
  long long seed = 1;
  double timeoutSeconds = 10.0;
};

struct Measurement {
  int runs = 0;
  int successes = 0;
  double lengthMedian = 0.0;  // over successful runs; NaN when none
  double timeMedian = 0.0;    // ms, warm runs
  double timeP95 = 0.0;
  double firstMs = 0.0;  // the first run on the instance (includes per-map preparation)
  std::map<std::string, double> phaseMedians;  // Result::timings, median over warm runs
  std::string failure;  // the first failure: "LocalMinimum at (x, y)" or "Timeout", ...
  Result last;          // the last warm run's result
};

double median(std::vector<double> values);
double percentile(std::vector<double> values, double p);  // p in [0, 1], nearest rank

// Runs `planner` settings.runs times (after one first run) on `problem`. `tick` is called after
// every run (progress bar).
Measurement measure(Planner& planner, const Problem& problem, const BenchSettings& settings,
                    const std::function<void()>& tick = {});

// One-line description of a failed result: "LocalMinimum at (61.2, 50.0)".
std::string describeFailure(const Result& result);

}  // namespace bd::cli
