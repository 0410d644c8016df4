// SPDX-License-Identifier: MIT
#include "planner/tracking/kanayama_controller.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "planner/core/input_error.h"

namespace bd {

TrackingError robotFrameError(const Pose2& ref, const Pose2& robot) {
  // The world offset seen from the robot: rotated by -theta into its frame.
  const Eigen::Vector2d e =
      Eigen::Rotation2Dd(-robot.theta) * Eigen::Vector2d(ref.x - robot.x, ref.y - robot.y);
  return {e.x(), e.y(), wrapAngle(ref.theta - robot.theta)};
}

KanayamaController::KanayamaController(const KanayamaGains& gains, const RobotProfile& profile)
    : m_gains(gains), m_profile(profile) {
  for (double k : {gains.k1, gains.k2, gains.k3})
    if (!std::isfinite(k) || k <= 0.0)
      throw InputError("Kanayama gains must be positive, got " + std::to_string(k));
  validate(profile);
}

VelocityCommand KanayamaController::law(const TrackingError& e, double vd, double wd) const {
  return {vd * std::cos(e.etheta) + m_gains.k1 * e.ex,
          wd + m_gains.k2 * vd * e.ey + m_gains.k3 * vd * std::sin(e.etheta)};
}

VelocityCommand KanayamaController::command(const TrackingError& e, double vd, double wd,
                                            const VelocityCommand& previous, double dt) const {
  VelocityCommand c = law(e, vd, wd);
  // Acceleration first, then speed: the result then never leaves the speed limits, and it is
  // reachable from `previous` whenever `previous` was within them.
  const double dv = m_profile.maxLinearAcceleration * dt;
  const double dw = m_profile.maxAngularAcceleration * dt;
  c.v = std::clamp(c.v, previous.v - dv, previous.v + dv);
  c.w = std::clamp(c.w, previous.w - dw, previous.w + dw);
  c.v = std::clamp(c.v, -m_profile.maxLinearSpeed, m_profile.maxLinearSpeed);
  c.w = std::clamp(c.w, -m_profile.maxAngularSpeed, m_profile.maxAngularSpeed);
  const double halfBase = m_profile.wheelBase / 2;
  const double limit = m_profile.wheelSpeedLimit();
  const auto outerWheel = [&](const VelocityCommand& u) {
    return std::abs(u.v) + std::abs(u.w) * halfBase;
  };
  if (outerWheel(c) > limit) {
    // Move back towards `previous` along the segment between them: every point of it is within
    // the acceleration and speed boxes, and `previous` is within the wheel limit when it came
    // from here. Outside the limit, start from zero (always within it).
    const VelocityCommand from = outerWheel(previous) <= limit ? previous : VelocityCommand{};
    double lo = 0.0, hi = 1.0;
    for (int i = 0; i < 40; ++i) {
      const double mid = (lo + hi) / 2;
      const VelocityCommand u{from.v + mid * (c.v - from.v), from.w + mid * (c.w - from.w)};
      (outerWheel(u) <= limit ? lo : hi) = mid;
    }
    c = {from.v + lo * (c.v - from.v), from.w + lo * (c.w - from.w)};
  }
  return c;
}

}  // namespace bd
