// SPDX-License-Identifier: MIT
#include "planner/optimizers/exact_optimizer.h"

#include <limits>

#include "planner/optimizers/history_recorder.h"

namespace bd {

OptimizerResult ExactOptimizer::minimise(const Objective& f, const SearchRegion& region,
                                         const OptimizerSettings& /*settings*/, Random& /*rng*/,
                                         OptimizerHistory* history) const {
  HistoryRecorder recorder(history, "exact");
  OptimizerResult result;
  result.value = std::numeric_limits<double>::infinity();
  for (Cell c : region.freeCells()) {
    const Point2 p = centreOf(c);
    const double v = f(p);
    ++result.evaluations;
    if (v < result.value) {  // first (row-major) minimum wins ties
      result.value = v;
      result.best = p;
      result.found = true;
    }
    if (recorder)  // one round per pixel centre: the scan, the best so far
      recorder.record({p}, {v}, 1, {result.best}, result.best, result.value, result.evaluations);
  }
  return result;
}

}  // namespace bd
