// SPDX-License-Identifier: MIT
#include "planner/tracking/reference_trajectory.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "planner/core/input_error.h"

namespace bd {

namespace {

// Turning `angle` (>= 0) from rest to rest with turn rate <= rate and acceleration <= accel.
double pivotDuration(double angle, double rate, double accel) {
  if (angle * accel <= rate * rate)
    return 2 * std::sqrt(angle / accel);
  return angle / rate + rate / accel;
}

// Angle turned and turn rate after tau seconds of that manoeuvre.
std::pair<double, double> pivotProfile(double angle, double rate, double accel, double tau) {
  const double total = pivotDuration(angle, rate, accel);
  const double peak = std::min(rate, std::sqrt(angle * accel));
  const double ramp = peak / accel;
  tau = std::clamp(tau, 0.0, total);
  if (tau < ramp)
    return {0.5 * accel * tau * tau, accel * tau};
  if (tau > total - ramp) {
    const double left = total - tau;
    return {angle - 0.5 * accel * left * left, accel * left};
  }
  return {0.5 * accel * ramp * ramp + peak * (tau - ramp), peak};
}

}  // namespace

ReferenceTrajectory::ReferenceTrajectory(std::vector<TrajectorySample> samples)
    : m_samples(std::move(samples)) {}

TrajectorySample ReferenceTrajectory::at(double t) const {
  if (m_samples.empty())
    return {};
  if (t <= m_samples.front().t) {
    TrajectorySample s = m_samples.front();
    s.t = t;
    return s;
  }
  if (t >= m_samples.back().t) {
    TrajectorySample s = m_samples.back();
    s.t = t;
    s.v = 0.0;
    s.w = 0.0;
    return s;
  }
  const auto it =
      std::upper_bound(m_samples.begin(), m_samples.end(), t,
                       [](double value, const TrajectorySample& s) { return value < s.t; });
  const TrajectorySample& b = *it;
  const TrajectorySample& a = *(it - 1);
  const double dt = b.t - a.t;
  const double tau = t - a.t;
  if (b.pivot) {
    const double angle = b.theta - a.theta;
    const auto [turned, rate] = pivotProfile(std::abs(angle), b.pivotRate, b.pivotAccel, tau);
    TrajectorySample r = a;
    r.t = t;
    r.theta = a.theta + std::copysign(turned, angle);
    r.kappa = 0.0;
    r.v = 0.0;
    r.w = std::copysign(rate, angle);
    r.pivot = false;
    return r;
  }
  const double accel = dt > 0 ? (b.v - a.v) / dt : 0.0;
  const double ds = b.s - a.s;
  const double travelled = std::clamp(a.v * tau + 0.5 * accel * tau * tau, 0.0, ds);
  const double f = ds > 0 ? travelled / ds : 0.0;
  TrajectorySample r;
  r.t = t;
  r.s = a.s + travelled;
  r.x = a.x + f * (b.x - a.x);
  r.y = a.y + f * (b.y - a.y);
  r.theta = a.theta + f * (b.theta - a.theta);
  r.kappa = a.kappa + f * (b.kappa - a.kappa);
  r.v = a.v + accel * tau;
  r.w = r.v * r.kappa;
  return r;
}

ReferenceTrajectory timeParameterise(const Curve& curve, const RobotProfile& profile,
                                     double desiredSpeed, double limitShare) {
  validate(profile);
  if (!(limitShare > 0.0 && limitShare <= 1.0))
    throw InputError("limit share must be in (0, 1], got " + std::to_string(limitShare));
  if (!std::isfinite(desiredSpeed) || desiredSpeed <= 0.0)
    throw InputError("desired speed must be positive, got " + std::to_string(desiredSpeed));
  if (curve.size() < 2)
    throw InputError("the curve to follow has fewer than two samples");
  const std::size_t n = curve.size();
  const double halfAlpha = limitShare * profile.maxAngularAcceleration / 2;
  const double maxAccel = limitShare * profile.maxLinearAcceleration;
  const double maxTurnRate = limitShare * profile.maxAngularSpeed;
  const double wheelLimit = limitShare * profile.wheelSpeedLimit();

  // dkappa/ds by differences over the neighbours.
  std::vector<double> dkappa(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t lo = i == 0 ? 0 : i - 1, hi = std::min(n - 1, i + 1);
    const double ds = curve[hi].s - curve[lo].s;
    if (ds > 0)
      dkappa[i] = (curve[hi].kappa - curve[lo].kappa) / ds;
  }
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> limit(n), accel(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double k = std::abs(curve[i].kappa);
    double v = std::min({desiredSpeed, limitShare * profile.maxLinearSpeed,
                         wheelLimit / (1 + k * profile.wheelBase / 2)});
    if (k > 0)
      v = std::min(v, maxTurnRate / k);
    if (std::abs(dkappa[i]) > 0)
      v = std::min(v, std::sqrt(halfAlpha / std::abs(dkappa[i])));
    limit[i] = v;
    accel[i] = std::min(maxAccel, k > 0 ? halfAlpha / k : inf);
  }
  limit.front() = 0.0;
  limit.back() = 0.0;
  for (std::size_t i = 1; i < n; ++i)
    if (curve[i].pivot)
      limit[i - 1] = limit[i] = 0.0;
  std::vector<double> v = limit;
  for (std::size_t i = 1; i < n; ++i) {
    const double ds = curve[i].s - curve[i - 1].s;
    const double a = std::min(accel[i], accel[i - 1]);
    v[i] = std::min(v[i], std::sqrt(v[i - 1] * v[i - 1] + 2 * a * ds));
  }
  for (std::size_t i = n - 1; i-- > 0;) {
    const double ds = curve[i + 1].s - curve[i].s;
    const double a = std::min(accel[i], accel[i + 1]);
    v[i] = std::min(v[i], std::sqrt(v[i + 1] * v[i + 1] + 2 * a * ds));
  }
  std::vector<TrajectorySample> samples(n);
  double t = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const CurveSample& c = curve[i];
    if (i > 0) {
      const double ds = c.s - curve[i - 1].s;
      if (c.pivot)
        t += pivotDuration(std::abs(c.theta - curve[i - 1].theta), maxTurnRate, 2 * halfAlpha);
      else  // tiny floor: a stretch with both ends at rest still takes finite time
        t += 2 * ds / std::max(v[i - 1] + v[i], 1e-9);
    }
    samples[i] = {t, c.s, c.x, c.y, c.theta, c.kappa, v[i], v[i] * c.kappa};
    if (c.pivot) {
      samples[i].pivot = true;
      samples[i].pivotRate = maxTurnRate;
      samples[i].pivotAccel = 2 * halfAlpha;
      samples[i].w = 0.0;
    }
  }
  return ReferenceTrajectory(std::move(samples));
}

ReferenceTrajectory buildReferenceTrajectory(const OccupancyGrid& map, const Path& path,
                                             const RobotProfile& profile,
                                             const TrajectoryOptions& options) {
  validate(profile);
  SmoothingOptions smoothing = options.smoothing;
  if (options.clearanceFromFootprint)
    smoothing.requiredClearance = profile.footprintRadius / map.resolution();
  return timeParameterise(smoothPath(map, path, smoothing), profile, options.desiredSpeed,
                          options.limitShare);
}

}  // namespace bd
