// SPDX-License-Identifier: MIT
// What an optimizer did inside one block, round by round, for teaching (the path-construction
// stepper shows the pack moving and the best value falling). Recorded only when the caller passes
// a history to Optimizer::minimise; normal planning passes none and records nothing.
#pragma once

#include <string>
#include <vector>

#include "planner/core/geometry.h"

namespace bd {

// One round: round 0 is the initialisation, round t >= 1 the t-th iteration.
struct OptimizerRound {
  // The population after the round, in the optimizer's own order: the wolves (GWO), particles
  // (PSO), individuals (GA) or food sources (ABC); one point for the exact search.
  std::vector<Point2> agents;
  std::vector<double> fitness;  // per agent; +infinity for a candidate outside the region
  // The points the method steers by, best first: GWO alpha, beta, delta; PSO the global best; GA
  // the elite; ABC the best source. Drawn apart from the rest of the population.
  std::vector<Point2> leaders;
  Point2 best;             // the best point valued so far (up to and including this round)
  double bestValue = 0.0;  // its value: never increases from round to round
  int evaluations = 0;     // objective calls so far, rejected candidates included
};

struct OptimizerHistory {
  std::string optimizer;  // "gwo", "pso", "ga", "abc", "exact"
  std::vector<OptimizerRound> rounds;
};

}  // namespace bd
