// SPDX-License-Identifier: MIT
// Grey Wolf Optimizer (Mirjalili, Mirjalili and Lewis 2014): the pack follows its three best
// wolves, alpha, beta and delta; the coefficient a decreases linearly from 2 to 0 over the
// iterations.
#pragma once

#include "planner/optimizers/optimizer.h"

namespace bd {

class GwoOptimizer final : public Optimizer {
 public:
  std::string name() const override { return "gwo"; }
  OptimizerResult minimise(const Objective& f, const SearchRegion& region,
                           const OptimizerSettings& settings, Random& rng,
                           OptimizerHistory* history) const override;
};

}  // namespace bd
