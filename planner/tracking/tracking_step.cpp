// SPDX-License-Identifier: MIT
#include "planner/tracking/tracking_step.h"

namespace bd {

ControlStep controlStep(const KanayamaController& controller, const ReferenceTrajectory& reference,
                        double t, const Pose2& pose, const VelocityCommand& previous, double dt) {
  ControlStep step;
  step.reference = reference.at(t);
  step.error = robotFrameError(step.reference.pose(), pose);
  // Feed forward the reference's mean speeds over the coming step, not those at its start: a
  // command is held for the whole step, and this makes it exact on a feasible reference.
  const TrajectorySample next = reference.at(t + dt);
  step.vd = (next.s - step.reference.s) / dt;
  step.wd = (next.theta - step.reference.theta) / dt;
  step.command = controller.command(step.error, step.vd, step.wd, previous, dt);
  return step;
}

}  // namespace bd
