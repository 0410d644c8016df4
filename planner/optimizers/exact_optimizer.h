// SPDX-License-Identifier: MIT
// Exhaustive search over the centre of every free pixel of the region: the reference the
// meta-heuristics are compared with (budget-free: it always evaluates every free pixel).
#pragma once

#include "planner/optimizers/optimizer.h"

namespace bd {

class ExactOptimizer final : public Optimizer {
 public:
  std::string name() const override { return "exact"; }
  OptimizerResult minimise(const Objective& f, const SearchRegion& region,
                           const OptimizerSettings& settings, Random& rng,
                           OptimizerHistory* history) const override;
};

}  // namespace bd
