// SPDX-License-Identifier: MIT
#include "app/cli/bench_runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

namespace bd::cli {

double median(std::vector<double> values) {
  if (values.empty())
    return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

double percentile(std::vector<double> values, double p) {
  if (values.empty())
    return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(values.size())));
  return values[std::clamp<std::size_t>(rank, 1, values.size()) - 1];
}

std::string describeFailure(const Result& result) {
  std::string text = toString(result.status);
  if (result.trap) {
    char where[64];
    std::snprintf(where, sizeof where, " at (%.1f, %.1f)", result.trap->x, result.trap->y);
    text += where;
  }
  if (result.status == PlanStatus::NoPath && !result.message.empty())
    text += " (" + result.message + ")";
  return text;
}

namespace {

double timedSolve(Planner& planner, const Problem& problem, double timeoutSeconds, Result& result) {
  const auto stop = StopCondition::withTimeout(std::chrono::duration<double>(timeoutSeconds));
  const auto t0 = std::chrono::steady_clock::now();
  result = planner.solve(problem, stop);
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

Measurement measure(Planner& planner, const Problem& problem, const BenchSettings& settings,
                    const std::function<void()>& tick) {
  const ParameterSpecs specs = planner.parameters();
  const bool seeded = findSpec(specs, "seed") != nullptr;
  Measurement m;
  Result result;
  Problem p = problem;
  if (seeded)
    p.parameters.set("seed", std::to_string(settings.seed));
  m.firstMs = timedSolve(planner, p, settings.timeoutSeconds, result);
  if (tick)
    tick();
  std::vector<double> times, lengths;
  std::map<std::string, std::vector<double>> phases;
  for (int i = 0; i < settings.runs; ++i) {
    if (seeded)
      p.parameters.set("seed", std::to_string(settings.seed + i));
    times.push_back(timedSolve(planner, p, settings.timeoutSeconds, result));
    ++m.runs;
    if (result.ok()) {
      ++m.successes;
      lengths.push_back(pathLength(result.path));
    } else if (m.failure.empty()) {
      m.failure = describeFailure(result);
    }
    for (const auto& t : result.timings)
      phases[t.phase].push_back(t.ms);
    if (tick)
      tick();
  }
  m.lengthMedian = median(lengths);
  m.timeMedian = median(times);
  m.timeP95 = percentile(times, 0.95);
  for (auto& [phase, values] : phases)
    m.phaseMedians[phase] = median(values);
  m.last = std::move(result);
  return m;
}

}  // namespace bd::cli
