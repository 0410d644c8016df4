// SPDX-License-Identifier: MIT
// Particle Swarm Optimization (Kennedy and Eberhart 1995) with the constriction-factor
// constants of Clerc and Kennedy 2002 (w = 0.7298, c1 = c2 = 1.49618) and a velocity limit.
#pragma once

#include "planner/optimizers/optimizer.h"

namespace bd {

class PsoOptimizer final : public Optimizer {
 public:
  std::string name() const override { return "pso"; }
  OptimizerResult minimise(const Objective& f, const SearchRegion& region,
                           const OptimizerSettings& settings, Random& rng,
                           OptimizerHistory* history) const override;
};

}  // namespace bd
