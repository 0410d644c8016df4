// SPDX-License-Identifier: MIT
// A differential-drive robot's kinematic limits as data: another robot is another profile, not
// another class. Units are SI (metres, seconds, radians).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "planner/core/parameters.h"

namespace bd {

struct RobotProfile {
  std::string name;
  double maxLinearSpeed = 0.0;          // m/s, forward and backward
  double maxAngularSpeed = 0.0;         // rad/s
  double maxLinearAcceleration = 0.0;   // m/s^2, speeding up and slowing down
  double maxAngularAcceleration = 0.0;  // rad/s^2
  double wheelBase = 0.0;               // m, distance between the two drive wheels
  double footprintRadius = 0.0;         // m, radius of the circle that covers the robot
  // m beyond the footprint that the planner keeps from obstacles where the map has room: the
  // margin for localisation and tracking errors.
  double clearance = 0.0;
  // m/s, the fastest a wheel may turn (its rim speed); a turn at speed v and rate w needs
  // v + |w| wheelBase / 2 on the outer wheel. 0 means maxLinearSpeed.
  double maxWheelSpeed = 0.0;

  double wheelSpeedLimit() const { return maxWheelSpeed > 0.0 ? maxWheelSpeed : maxLinearSpeed; }
};

// The Pioneer 3-DX (the paper's robot). See robot_profile.cpp for the source of every figure.
RobotProfile pioneer3dxProfile();

// Profile names in a stable order ("p3dx" first, the default).
std::vector<std::string> robotProfileNames();

// nullopt for an unknown name.
std::optional<RobotProfile> findRobotProfile(const std::string& name);

// Throws InputError naming the field when a limit is not positive and finite (the clearance may be
// 0).
void validate(const RobotProfile& profile);

// Sets the planner parameters the robot decides, "robot-radius" (the footprint) and "clearance",
// for those of them the planner has (`specs`). One robot for the planner and the tracking.
void applyRobot(const RobotProfile& profile, const ParameterSpecs& specs, ParameterSet& set);

}  // namespace bd
