// SPDX-License-Identifier: MIT
#include "planner/tracking/tracking_simulation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "planner/core/input_error.h"
#include "planner/tracking/tracking_step.h"
#include "planner/tracking/unicycle.h"

namespace bd {

namespace {

double distanceToSegment(double px, double py, const TrajectorySample& a,
                         const TrajectorySample& b) {
  const double abx = b.x - a.x, aby = b.y - a.y;
  const double l2 = abx * abx + aby * aby;
  double t = l2 > 0 ? ((px - a.x) * abx + (py - a.y) * aby) / l2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(px - (a.x + t * abx), py - (a.y + t * aby));
}

double distanceToCurve(double px, double py, const std::vector<TrajectorySample>& curve) {
  if (curve.size() == 1)
    return std::hypot(px - curve[0].x, py - curve[0].y);
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < curve.size(); ++i)
    best = std::min(best, distanceToSegment(px, py, curve[i - 1], curve[i]));
  return best;
}

TrackingMetrics measure(const std::vector<TrackingStep>& steps,
                        const ReferenceTrajectory& reference) {
  TrackingMetrics m;
  std::vector<double> ex, ey, eth;
  for (const TrackingStep& s : steps) {
    ex.push_back(s.reference.x - s.actual.x);
    ey.push_back(s.reference.y - s.actual.y);
    eth.push_back(wrapAngle(s.reference.theta - s.actual.theta));
    m.maxPositionError = std::max(m.maxPositionError, std::hypot(ex.back(), ey.back()));
    m.maxCrossTrack =
        std::max(m.maxCrossTrack, distanceToCurve(s.actual.x, s.actual.y, reference.samples()));
  }
  m.x = errorStats(ex);
  m.y = errorStats(ey);
  m.theta = errorStats(eth);
  if (!steps.empty())
    m.finalPositionError = std::hypot(ex.back(), ey.back());
  return m;
}

}  // namespace

TrackingResult simulateTracking(const ReferenceTrajectory& reference, const RobotProfile& profile,
                                const KanayamaGains& gains, const SimulationOptions& options) {
  if (reference.empty())
    throw InputError("the reference trajectory is empty");
  if (!std::isfinite(options.dt) || options.dt <= 0.0)
    throw InputError("simulation step must be positive, got " + std::to_string(options.dt));
  if (!std::isfinite(options.noiseStd) || options.noiseStd < 0.0)
    throw InputError("noise must be zero or positive, got " + std::to_string(options.noiseStd));
  if (!std::isfinite(options.settleTime) || options.settleTime < 0.0)
    throw InputError("settle time must be zero or positive, got " +
                     std::to_string(options.settleTime));
  const KanayamaController controller(gains, profile);
  std::mt19937_64 rng(options.seed);
  std::normal_distribution<double> noise(0.0, 1.0);

  TrackingResult result;
  const Pose2 start = reference.at(0.0).pose();
  Pose2 pose{start.x + options.initialOffset.x, start.y + options.initialOffset.y,
             start.theta + options.initialOffset.theta};
  VelocityCommand previous;
  const double end = reference.duration() + options.settleTime;
  const auto stepCount = static_cast<long>(std::ceil(end / options.dt));
  result.steps.reserve(stepCount + 1);
  for (long k = 0; k <= stepCount; ++k) {
    const double t = k * options.dt;
    const ControlStep control = controlStep(controller, reference, t, pose, previous, options.dt);
    const TrajectorySample& r = control.reference;
    const VelocityCommand c = control.command;
    result.steps.push_back({t, r.pose(), pose, control.error, control.vd, control.wd, c.v, c.w});
    if (t >= reference.duration() &&
        std::hypot(r.x - pose.x, r.y - pose.y) <= options.goalTolerance) {
      result.metrics.reachedGoal = true;
      result.metrics.completionTime = t;
      break;
    }
    double v = c.v, w = c.w;
    if (options.noiseStd > 0.0) {
      v += options.noiseStd * noise(rng);
      w += options.noiseStd * noise(rng);
    }
    pose = rk4Step(pose, v, w, options.dt);
    previous = c;
  }
  const bool reached = result.metrics.reachedGoal;
  const double completion = result.metrics.completionTime;
  result.metrics = measure(result.steps, reference);
  result.metrics.reachedGoal = reached;
  result.metrics.completionTime = reached ? completion : result.steps.back().t;
  return result;
}

}  // namespace bd
