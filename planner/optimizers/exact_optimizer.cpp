// SPDX-License-Identifier: MIT
#include "planner/optimizers/exact_optimizer.h"

#include <limits>

namespace bd {

OptimizerResult ExactOptimizer::minimise(const Objective& f, const SearchRegion& region,
                                         const OptimizerSettings& /*settings*/,
                                         Random& /*rng*/) const {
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
  }
  return result;
}

}  // namespace bd
