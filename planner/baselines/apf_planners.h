// SPDX-License-Identifier: MIT
// `apf`: the standard artificial potential field (Khatib 1986): normalised gradient steps down the
// unmodified Bulldozer field F = a*E + b*sum G (bd::potentialField, bilinearly interpolated).
// `adaptive-apf`: the same descent with gains that adapt when it is trapped, the family of
// adaptive-gain APFs the paper compares with (its reference [82]; the paper's source carries no
// bibliography, so the rule below is this product's, documented rather than attributed):
//   F = ka * a*E + kr * b*sum G, ka = kr = 1 at the start. Each time a trap is detected, the gains
//   move by the "adapt" percentage p (the paper's 5/10/15% column): kr *= 1 + p, ka *= 1 - p, and
//   the descent goes on from the trap; once the robot is closer to the goal than the trap was (by
//   two steps), the gains relax back towards 1 by the same factor per step. After
//   "max-adaptations" traps it gives up. A larger p escapes in fewer cycles, but pushes harder.
//
// A trap: the gradient vanishes, or over the last "window" steps the robot moved less than a
// quarter of the distance it stepped (it oscillates), or every step, even shortened to an eighth,
// would enter an obstacle. Both planners then return LocalMinimum with Result::trap at the centroid
// of the last window of positions (or the stuck point), never a partial path.
#pragma once

#include <memory>

#include "planner/baselines/baseline_support.h"
#include "planner/core/grid2d.h"
#include "planner/field/potential_field.h"
#include "planner/core/planner.h"

namespace bd::baselines {

class ApfPlanner : public Planner {
 public:
  explicit ApfPlanner(bool adaptive = false) : m_adaptive(adaptive) {}

  std::string name() const override { return m_adaptive ? "adaptive-apf" : "apf"; }
  std::string description() const override;
  ParameterSpecs parameters() const override;
  Result solve(const Problem& problem, const StopCondition& stop) override;

 private:
  bool m_adaptive;
  InflatedMapCache m_inflated;
  // The repulsive part depends only on the map and (b, sigma): kept for the next goal.
  FieldParameters m_fieldParams;
  bool m_haveRepulsive = false;
  Grid2D<double> m_repulsive;
};

}  // namespace bd::baselines
