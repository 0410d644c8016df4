// SPDX-License-Identifier: MIT
#include "planner/optimizers/ga_optimizer.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "planner/optimizers/budgeted_objective.h"
#include "planner/optimizers/history_recorder.h"

namespace bd {

OptimizerResult GaOptimizer::minimise(const Objective& f, const SearchRegion& region,
                                      const OptimizerSettings& settings, Random& rng,
                                      OptimizerHistory* history) const {
  HistoryRecorder recorder(history, "ga");
  if (region.empty())
    return {};
  constexpr double kCrossover = 0.9, kMutation = 0.1, kBlend = 0.5, kMutationSigma = 0.1;
  BudgetedObjective eval(f, region, settings.budget());
  std::normal_distribution<double> gauss(0.0, 1.0);
  const int n = std::max(2, settings.population);
  std::uniform_int_distribution<int> pick(0, n - 1);
  const double spanX = region.x1() - region.x0(), spanY = region.y1() - region.y0();

  std::vector<Point2> pop(n);
  std::vector<double> fit(n);
  int placed = 0;
  for (; placed < n && !eval.exhausted(); ++placed) {
    pop[placed] = region.randomPoint(rng);
    fit[placed] = eval(pop[placed]);
  }
  // The elite: the fittest individual, carried into the next generation unchanged.
  auto fittest = [&] {
    return pop[std::min_element(fit.begin(), fit.begin() + placed) - fit.begin()];
  };
  if (recorder)
    recorder.round(pop, fit, placed, {fittest()}, eval);
  auto tournament = [&]() {
    const int a = pick(rng), b = pick(rng);
    return fit[a] <= fit[b] ? a : b;
  };
  auto blend = [&](double p, double q) {
    const double lo = std::min(p, q), hi = std::max(p, q), d = hi - lo;
    return lo - kBlend * d + rng.uniform() * (1 + 2 * kBlend) * d;
  };
  std::vector<Point2> next(n);
  std::vector<double> nextFit(n);
  for (int t = 0; t < std::max(1, settings.iterations) && !eval.exhausted(); ++t) {
    const int elite = static_cast<int>(std::min_element(fit.begin(), fit.end()) - fit.begin());
    next[0] = pop[elite];
    nextFit[0] = fit[elite];
    int filled = 1;
    for (; filled < n && !eval.exhausted(); ++filled) {
      const Point2 p = pop[tournament()], q = pop[tournament()];
      Point2 child = p;
      if (rng.uniform() < kCrossover)
        child = {blend(p.x, q.x), blend(p.y, q.y)};
      if (rng.uniform() < kMutation)
        child.x += gauss(rng) * kMutationSigma * spanX;
      if (rng.uniform() < kMutation)
        child.y += gauss(rng) * kMutationSigma * spanY;
      next[filled] = region.clamp(child);
      nextFit[filled] = eval(next[filled]);
    }
    for (int i = 0; i < filled; ++i) {
      pop[i] = next[i];
      fit[i] = nextFit[i];
    }
    if (recorder)
      recorder.round(pop, fit, placed, {fittest()}, eval);
  }
  return eval.result();
}

}  // namespace bd
