// SPDX-License-Identifier: MIT
// Artificial Bee Colony (Karaboga 2005): employed, onlooker and scout bees over population / 2
// food sources, abandoning a source after `limit` fruitless trials.
#pragma once

#include "planner/optimizers/optimizer.h"

namespace bd {

class AbcOptimizer final : public Optimizer {
 public:
  std::string name() const override { return "abc"; }
  OptimizerResult minimise(const Objective& f, const SearchRegion& region,
                           const OptimizerSettings& settings, Random& rng,
                           OptimizerHistory* history) const override;
};

}  // namespace bd
