// SPDX-License-Identifier: MIT
#include "planner/optimizers/pso_optimizer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/optimizers/budgeted_objective.h"
#include "planner/optimizers/history_recorder.h"

namespace bd {

OptimizerResult PsoOptimizer::minimise(const Objective& f, const SearchRegion& region,
                                       const OptimizerSettings& settings, Random& rng,
                                       OptimizerHistory* history) const {
  HistoryRecorder recorder(history, "pso");
  if (region.empty())
    return {};
  constexpr double kInertia = 0.7298, kCognitive = 1.49618, kSocial = 1.49618;
  BudgetedObjective eval(f, region, settings.budget());
  const int n = std::max(1, settings.population);
  const double vmaxX = 0.2 * (region.x1() - region.x0()), vmaxY = 0.2 * (region.y1() - region.y0());
  std::vector<Point2> x(n), v(n), best(n);
  std::vector<double> bestValue(n, std::numeric_limits<double>::infinity());
  Point2 global{};
  double globalValue = std::numeric_limits<double>::infinity();
  std::vector<double> value;  // the particles' current values, for the history only
  if (recorder)
    value.assign(n, std::numeric_limits<double>::infinity());
  int placed = 0;
  for (int i = 0; i < n && !eval.exhausted(); ++i, ++placed) {
    x[i] = region.randomPoint(rng);
    v[i] = {(2 * rng.uniform() - 1) * vmaxX, (2 * rng.uniform() - 1) * vmaxY};
    best[i] = x[i];
    bestValue[i] = eval(x[i]);
    if (recorder)
      value[i] = bestValue[i];
    if (bestValue[i] < globalValue) {
      globalValue = bestValue[i];
      global = x[i];
    }
  }
  if (recorder)
    recorder.round(x, value, placed, {global}, eval);
  for (int t = 0; t < std::max(1, settings.iterations) && !eval.exhausted(); ++t) {
    for (int i = 0; i < n && !eval.exhausted(); ++i) {
      v[i].x = kInertia * v[i].x + kCognitive * rng.uniform() * (best[i].x - x[i].x) +
               kSocial * rng.uniform() * (global.x - x[i].x);
      v[i].y = kInertia * v[i].y + kCognitive * rng.uniform() * (best[i].y - x[i].y) +
               kSocial * rng.uniform() * (global.y - x[i].y);
      v[i].x = std::clamp(v[i].x, -vmaxX, vmaxX);
      v[i].y = std::clamp(v[i].y, -vmaxY, vmaxY);
      x[i] = region.clamp(x[i] + v[i]);
      const double v = eval(x[i]);
      if (recorder)
        value[i] = v;
      if (v < bestValue[i]) {
        bestValue[i] = v;
        best[i] = x[i];
        if (v < globalValue) {
          globalValue = v;
          global = x[i];
        }
      }
    }
    if (recorder)
      recorder.round(x, value, placed, {global}, eval);
  }
  return eval.result();
}

}  // namespace bd
