// SPDX-License-Identifier: MIT
#include "planner/tracking/robot_profile.h"

#include <cmath>
#include <functional>
#include <iomanip>
#include <sstream>
#include <utility>

#include "planner/core/input_error.h"

namespace bd {

RobotProfile pioneer3dxProfile() {
  RobotProfile p;
  p.name = "p3dx";
  // Adept MobileRobots' Pioneer 3-DX datasheet: top speed 1.2 m/s, rotation 300 deg/s. (ARIA's
  // ArRobotP3DX firmware maxima are higher, 2.2 m/s and 500 deg/s; the datasheet figures are what
  // the robot sustains.)
  p.maxLinearSpeed = 1.2;
  p.maxAngularSpeed = 300.0 * M_PI / 180.0;
  // Assumption: the datasheet gives no acceleration. ARIA's default parameter files ship
  // conservative accelerations (about 0.3 m/s^2, 100 deg/s^2); we take 0.5 m/s^2 and 100 deg/s^2,
  // which a P3-DX reaches comfortably without wheel slip.
  p.maxLinearAcceleration = 0.5;
  p.maxAngularAcceleration = 100.0 * M_PI / 180.0;
  // Assumption: the track width between the 195 mm drive wheels is about 0.33 m (the figure the
  // common Gazebo P3-DX models use; the body is 0.381 m wide outside the wheels, 0.425 m in ARIA).
  p.wheelBase = 0.33;
  // ARIA's ArRobotP3DX: robot radius 250 mm (body 511 mm long, 425 mm wide with the wheels).
  p.footprintRadius = 0.25;
  // Assumption: 0.10 m of margin, for the localisation error of a laser-localised P3-DX (AMCL
  // keeps it to about 5 cm) plus the tracking error beside the path (the Kanayama tracking of the
  // paper's maps stays within a few cm, bulldozer track's cross-track error); 2 px on the paper's
  // maps, 1 px at ROS's common 0.1 m/px.
  p.clearance = 0.10;
  p.maxWheelSpeed = 1.2;
  return p;
}

namespace {

const std::vector<std::pair<std::string, std::function<RobotProfile()>>>& profiles() {
  static const std::vector<std::pair<std::string, std::function<RobotProfile()>>> table = {
      {"p3dx", pioneer3dxProfile},
  };
  return table;
}

void requirePositive(double value, const char* field, const std::string& profile) {
  if (!std::isfinite(value) || value <= 0.0)
    throw InputError("robot profile '" + profile + "': " + field + " must be positive, got " +
                     std::to_string(value));
}

}  // namespace

std::vector<std::string> robotProfileNames() {
  std::vector<std::string> names;
  for (const auto& [name, make] : profiles())
    names.push_back(name);
  return names;
}

std::optional<RobotProfile> findRobotProfile(const std::string& name) {
  for (const auto& [n, make] : profiles())
    if (n == name)
      return make();
  return std::nullopt;
}

void validate(const RobotProfile& p) {
  requirePositive(p.maxLinearSpeed, "max linear speed", p.name);
  requirePositive(p.maxAngularSpeed, "max angular speed", p.name);
  requirePositive(p.maxLinearAcceleration, "max linear acceleration", p.name);
  requirePositive(p.maxAngularAcceleration, "max angular acceleration", p.name);
  requirePositive(p.wheelBase, "wheel base", p.name);
  requirePositive(p.footprintRadius, "footprint radius", p.name);
  requirePositive(p.wheelSpeedLimit(), "max wheel speed", p.name);
  if (!std::isfinite(p.clearance) || p.clearance < 0.0)
    throw InputError("robot profile '" + p.name + "': clearance must be >= 0, got " +
                     std::to_string(p.clearance));
}

void applyRobot(const RobotProfile& profile, const ParameterSpecs& specs, ParameterSet& set) {
  auto text = [](double v) {
    std::ostringstream os;
    os << std::setprecision(12) << v;
    return os.str();
  };
  if (findSpec(specs, "robot-radius"))
    set.set("robot-radius", text(profile.footprintRadius));
  if (findSpec(specs, "clearance"))
    set.set("clearance", text(profile.clearance));
}

}  // namespace bd
