// SPDX-License-Identifier: MIT
#include "planner/optimizers/abc_optimizer.h"

#include <algorithm>
#include <cmath>

#include "planner/optimizers/budgeted_objective.h"
#include "planner/optimizers/history_recorder.h"

namespace bd {

OptimizerResult AbcOptimizer::minimise(const Objective& f, const SearchRegion& region,
                                       const OptimizerSettings& settings, Random& rng,
                                       OptimizerHistory* history) const {
  HistoryRecorder recorder(history, "abc");
  if (region.empty())
    return {};
  BudgetedObjective eval(f, region, settings.budget());
  const int sources = std::max(2, settings.population / 2);
  const int limit = sources * 2;  // SN * D, Karaboga's usual choice
  std::uniform_int_distribution<int> pickSource(0, sources - 1);
  std::vector<Point2> food(sources);
  std::vector<double> value(sources);
  std::vector<int> trials(sources, 0);
  int placed = 0;
  for (; placed < sources && !eval.exhausted(); ++placed) {
    food[placed] = region.randomPoint(rng);
    value[placed] = eval(food[placed]);
  }
  // The best food source: what the bees' search is steered by.
  auto bestSource = [&] {
    return food[std::min_element(value.begin(), value.begin() + placed) - value.begin()];
  };
  if (recorder)
    recorder.round(food, value, placed, {bestSource()}, eval);
  // Karaboga's fitness for minimisation: 1 / (1 + f) for f >= 0, 1 + |f| otherwise.
  auto fitness = [](double v) {
    if (!std::isfinite(v))
      return 0.0;
    return v >= 0 ? 1.0 / (1.0 + v) : 1.0 + std::abs(v);
  };
  // v_ij = x_ij + phi (x_ij - x_kj) in one random dimension, greedy replacement.
  auto tryNeighbour = [&](int i) {
    int k = pickSource(rng);
    if (k == i)
      k = (k + 1) % sources;
    const double phi = 2 * rng.uniform() - 1;
    Point2 cand = food[i];
    if (rng.uniform() < 0.5)
      cand.x += phi * (food[i].x - food[k].x);
    else
      cand.y += phi * (food[i].y - food[k].y);
    cand = region.clamp(cand);
    const double v = eval(cand);
    if (v < value[i]) {
      food[i] = cand;
      value[i] = v;
      trials[i] = 0;
    } else {
      ++trials[i];
    }
  };
  for (int t = 0; t < std::max(1, settings.iterations) && !eval.exhausted(); ++t) {
    for (int i = 0; i < sources && !eval.exhausted(); ++i)
      tryNeighbour(i);  // employed bees
    double total = 0;
    for (int i = 0; i < sources; ++i)
      total += fitness(value[i]);
    for (int b = 0; b < sources && !eval.exhausted(); ++b) {  // onlookers, roulette wheel
      double r = rng.uniform() * total;
      int i = 0;
      for (; i < sources - 1; ++i) {
        r -= fitness(value[i]);
        if (r <= 0)
          break;
      }
      tryNeighbour(i);
    }
    // One scout per cycle: the most exhausted source beyond the limit is abandoned.
    const int worst =
        static_cast<int>(std::max_element(trials.begin(), trials.end()) - trials.begin());
    if (trials[worst] > limit && !eval.exhausted()) {
      food[worst] = region.randomPoint(rng);
      value[worst] = eval(food[worst]);
      trials[worst] = 0;
    }
    if (recorder)
      recorder.round(food, value, placed, {bestSource()}, eval);
  }
  return eval.result();
}

}  // namespace bd
