// SPDX-License-Identifier: MIT
// `prm`, `rrt`, `rrt-star`, `rrt-connect`: OMPL's planners (Kavraki et al. 1996; LaValle 1998;
// Karaman and Frazzoli 2011; Kuffner and LaValle 2000) in the map's 2-D pixel space.
//
// The space is a RealVectorStateSpace over [0, width] x [0, height]; a state is valid when its
// pixel is free on the robot-radius-inflated map, and a motion is checked exactly against the
// pixels it crosses (line_of_sight.h), which is finer than OMPL's discrete checking at about one
// pixel and guarantees collision-free paths. Every random number OMPL draws comes from generators
// seeded from the "seed" parameter (per instance, RNG::setLocalSeed), so a run repeats exactly
// whatever ran before it in the process; OMPL's console output is silenced once per process.
//
// PRM builds a roadmap of "samples" milestones first (the paper's 150/200/250), then adds start and
// goal and keeps growing (two uniform batches per expansion batch, as OMPL's PRM does, but counted
// in milestones rather than seconds, so it is deterministic) until they are joined: the first exact
// solution ends it, unless "optimise-time" asks it to keep improving (then it is time-dependent).
// RRT and RRT-Connect stop at their first exact solution; RRT* runs "samples" iterations and
// returns its best path. All give up after "max-samples" samples (NoPath, saying so). A start and
// goal in different free components are NoPath at once, without sampling.
#pragma once

#include <string>

#include "planner/baselines/baseline_support.h"
#include "planner/core/planner.h"

namespace bd::baselines {

class OmplPlanner : public Planner {
 public:
  enum class Kind { Prm, Rrt, RrtStar, RrtConnect };
  explicit OmplPlanner(Kind kind) : m_kind(kind) {}

  std::string name() const override;
  std::string description() const override;
  ParameterSpecs parameters() const override;
  Result solve(const Problem& problem, const StopCondition& stop) override;

 private:
  Kind m_kind;
  InflatedMapCache m_inflated;
  std::unique_ptr<Components> m_components;
};

}  // namespace bd::baselines
