// SPDX-License-Identifier: MIT
#include "planner/optimizers/gwo_optimizer.h"

#include <array>
#include <cmath>
#include <limits>

#include "planner/optimizers/budgeted_objective.h"
#include "planner/optimizers/history_recorder.h"

namespace bd {

OptimizerResult GwoOptimizer::minimise(const Objective& f, const SearchRegion& region,
                                       const OptimizerSettings& settings, Random& rng,
                                       OptimizerHistory* history) const {
  HistoryRecorder recorder(history, "gwo");
  if (region.empty())
    return {};
  BudgetedObjective eval(f, region, settings.budget());
  const int n = std::max(1, settings.population);
  std::vector<Point2> wolves(n);
  std::vector<double> fitness(n);

  // The leaders are the three best positions seen so far (as in the authors' reference code).
  std::array<Point2, 3> leader{};
  std::array<double, 3> leaderScore;
  leaderScore.fill(std::numeric_limits<double>::infinity());
  auto rank = [&](Point2 p, double v) {
    if (v < leaderScore[0]) {
      leader = {p, leader[0], leader[1]};
      leaderScore = {v, leaderScore[0], leaderScore[1]};
    } else if (v < leaderScore[1]) {
      leader[2] = leader[1];
      leaderScore[2] = leaderScore[1];
      leader[1] = p;
      leaderScore[1] = v;
    } else if (v < leaderScore[2]) {
      leader[2] = p;
      leaderScore[2] = v;
    }
  };

  int placed = 0;
  for (; placed < n && !eval.exhausted(); ++placed) {
    wolves[placed] = region.randomPoint(rng);
    fitness[placed] = eval(wolves[placed]);
    rank(wolves[placed], fitness[placed]);
  }
  // With fewer than three distinct leaders, the missing ones follow the alpha.
  for (int k = 1; k < 3; ++k)
    if (!std::isfinite(leaderScore[k]))
      leader[k] = leader[k - 1];
  if (recorder)
    recorder.round(wolves, fitness, placed, {leader.begin(), leader.end()}, eval);

  const int iterations = std::max(1, settings.iterations);
  for (int t = 0; t < iterations && !eval.exhausted(); ++t) {
    const double a = 2.0 - 2.0 * t / iterations;  // linearly from 2 towards 0
    for (int i = 0; i < n && !eval.exhausted(); ++i) {
      Point2 next{0.0, 0.0};
      for (int k = 0; k < 3; ++k) {
        const double A1 = 2.0 * a * rng.uniform() - a, C1 = 2.0 * rng.uniform();
        const double A2 = 2.0 * a * rng.uniform() - a, C2 = 2.0 * rng.uniform();
        const double dx = std::abs(C1 * leader[k].x - wolves[i].x);
        const double dy = std::abs(C2 * leader[k].y - wolves[i].y);
        next = next + Point2{leader[k].x - A1 * dx, leader[k].y - A2 * dy} * (1.0 / 3.0);
      }
      wolves[i] = region.clamp(next);
      fitness[i] = eval(wolves[i]);
      rank(wolves[i], fitness[i]);
    }
    for (int k = 1; k < 3; ++k)
      if (!std::isfinite(leaderScore[k]))
        leader[k] = leader[k - 1];
    if (recorder)
      recorder.round(wolves, fitness, placed, {leader.begin(), leader.end()}, eval);
  }
  return eval.result();
}

}  // namespace bd
