// SPDX-License-Identifier: MIT
// `fluid`: the harmonic-potential (potential-flow) planner, the classical fluid analogue without
// local minima (Connolly, Burns and Weiss 1990; Kim and Khosla 1992). Laplace's equation is solved
// on the free pixels by successive over-relaxation, obstacles and the map's outside held high, the
// goal pixel as the sink; the path is the steepest descent over 8-neighbours (no corner cutting),
// strictly decreasing, from the start's pixel to the goal's.
//
// Numerics: the solver works on w = 1 - u (obstacles 0, goal 1), because far from the goal u is
// so close to 1 that a double would round it to 1 and flatten the descent, while w keeps its
// relative precision down to 1e-308. It stops when no pixel's w changes by more than "tolerance"
// relative to itself in a sweep, or after "iterations" sweeps. Where the potential is still flat
// or not converged, the descent stalls: LocalMinimum, at that pixel (more iterations fix it; in
// long corridors the harmonic potential can underflow even a double, a known limit of the method).
#pragma once

#include <vector>

#include "planner/baselines/baseline_support.h"
#include "planner/core/planner.h"

namespace bd::baselines {

class FluidPlanner : public Planner {
 public:
  std::string name() const override { return "fluid"; }
  std::string description() const override;
  ParameterSpecs parameters() const override;
  Result solve(const Problem& problem, const StopCondition& stop) override;

 private:
  InflatedMapCache m_inflated;
  std::unique_ptr<Components> m_components;
  std::vector<double> m_w;  // 1 - u, reused across queries
};

}  // namespace bd::baselines
