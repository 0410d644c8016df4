// SPDX-License-Identifier: MIT
// One control period of the tracking loop: the reference at time t, the error the controller sees,
// the feed-forward speeds and the saturated command. simulateTracking and the robot simulator
// (planner/vehicle_sim/simulated_vehicle.h) both step with it.
#pragma once

#include "planner/tracking/kanayama_controller.h"
#include "planner/tracking/pose.h"
#include "planner/tracking/reference_trajectory.h"

namespace bd {

struct ControlStep {
  TrajectorySample reference;  // at t
  TrackingError error;         // the reference seen from the robot
  double vd = 0.0, wd = 0.0;   // the reference's mean speeds over [t, t + dt]
  VelocityCommand command;     // saturated, to hold over [t, t + dt)
};

// `previous` is the command held over the step before (the acceleration limits start from it).
ControlStep controlStep(const KanayamaController& controller, const ReferenceTrajectory& reference,
                        double t, const Pose2& pose, const VelocityCommand& previous, double dt);

}  // namespace bd
