// SPDX-License-Identifier: MIT
// A real-coded Genetic Algorithm: binary tournament selection, blend crossover (BLX-0.5),
// Gaussian mutation and one elite, as in the paper's comparison.
#pragma once

#include "planner/optimizers/optimizer.h"

namespace bd {

class GaOptimizer final : public Optimizer {
 public:
  std::string name() const override { return "ga"; }
  OptimizerResult minimise(const Objective& f, const SearchRegion& region,
                           const OptimizerSettings& settings, Random& rng,
                           OptimizerHistory* history) const override;
};

}  // namespace bd
