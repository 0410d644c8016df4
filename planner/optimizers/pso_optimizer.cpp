// SPDX-License-Identifier: MIT
#include "planner/optimizers/pso_optimizer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/optimizers/budgeted_objective.h"

namespace bd {

OptimizerResult PsoOptimizer::minimise(const Objective& f, const SearchRegion& region,
                                       const OptimizerSettings& settings, Random& rng) const {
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
  for (int i = 0; i < n && !eval.exhausted(); ++i) {
    x[i] = region.randomPoint(rng);
    v[i] = {(2 * rng.uniform() - 1) * vmaxX, (2 * rng.uniform() - 1) * vmaxY};
    best[i] = x[i];
    bestValue[i] = eval(x[i]);
    if (bestValue[i] < globalValue) {
      globalValue = bestValue[i];
      global = x[i];
    }
  }
  for (int t = 0; t < std::max(1, settings.iterations) && !eval.exhausted(); ++t) {
    for (int i = 0; i < n && !eval.exhausted(); ++i) {
      v[i].x = kInertia * v[i].x + kCognitive * rng.uniform() * (best[i].x - x[i].x) +
               kSocial * rng.uniform() * (global.x - x[i].x);
      v[i].y = kInertia * v[i].y + kCognitive * rng.uniform() * (best[i].y - x[i].y) +
               kSocial * rng.uniform() * (global.y - x[i].y);
      v[i].x = std::clamp(v[i].x, -vmaxX, vmaxX);
      v[i].y = std::clamp(v[i].y, -vmaxY, vmaxY);
      x[i] = region.clamp(x[i] + v[i]);
      const double value = eval(x[i]);
      if (value < bestValue[i]) {
        bestValue[i] = value;
        best[i] = x[i];
        if (value < globalValue) {
          globalValue = value;
          global = x[i];
        }
      }
    }
  }
  return eval.result();
}

}  // namespace bd
