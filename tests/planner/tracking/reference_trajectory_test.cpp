// SPDX-License-Identifier: MIT
#include "planner/tracking/reference_trajectory.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "planner/core/input_error.h"

namespace bd {
namespace {

TEST(ReferenceTrajectory, RespectsTheRobotLimits) {
  const OccupancyGrid map(200, 200, 0.05);
  const Path path{{20, 20}, {180, 20}, {60, 60}, {180, 180}};  // a sharp corner and a wide one
  const RobotProfile p = pioneer3dxProfile();
  TrajectoryOptions options;
  options.desiredSpeed = 0.8;
  const ReferenceTrajectory ref = buildReferenceTrajectory(map, path, p, options);
  const auto& s = ref.samples();
  ASSERT_GT(s.size(), 100u);
  EXPECT_EQ(s.front().v, 0.0);
  EXPECT_EQ(s.back().v, 0.0);
  double fastest = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_LE(s[i].v, options.desiredSpeed + 1e-12);
    // The reference leaves a share of every limit to the controller.
    const double share = kDefaultLimitShare;
    EXPECT_LE(std::abs(s[i].w), share * p.maxAngularSpeed + 1e-9);
    EXPECT_LE(s[i].v + std::abs(s[i].w) * p.wheelBase / 2, share * p.wheelSpeedLimit() + 1e-9);
    fastest = std::max(fastest, s[i].v);
    if (i == 0)
      continue;
    const double dt = s[i].t - s[i - 1].t;
    ASSERT_GT(dt, 0.0);
    EXPECT_LE(std::abs(s[i].v - s[i - 1].v) / dt,
              kDefaultLimitShare * p.maxLinearAcceleration * (1 + 1e-6));
    // The angular budget is split between its two terms per sample: allow the discretisation.
    EXPECT_LE(std::abs(s[i].w - s[i - 1].w) / dt, p.maxAngularAcceleration) << i;
  }
  EXPECT_NEAR(fastest, options.desiredSpeed, 1e-9);  // the long straights reach v_d
}

// On constant-curvature arcs fast enough that the speed, wheel and turn-rate limits bind (dkappa
// = 0, so no angular-acceleration term caps them first), the reference still keeps the share.
TEST(ReferenceTrajectory, ArcsAtTheLimitsKeepTheShare) {
  const RobotProfile p = pioneer3dxProfile();
  for (const double kappa : {0.0, 0.5, 2.0, 8.0}) {
    Curve curve;
    const double ds = 0.01;
    for (int i = 0; i <= 4000; ++i) {
      const double s = i * ds;
      CurveSample c;
      c.s = s;
      c.theta = kappa * s;
      c.x = kappa > 0 ? std::sin(kappa * s) / kappa : s;
      c.y = kappa > 0 ? (1 - std::cos(kappa * s)) / kappa : 0.0;
      c.kappa = kappa;
      curve.push_back(c);
    }
    const ReferenceTrajectory ref = timeParameterise(curve, p, 10.0);
    double fastest = 0.0;
    for (const TrajectorySample& t : ref.samples()) {
      EXPECT_LE(t.v, kDefaultLimitShare * p.maxLinearSpeed + 1e-9) << kappa;
      EXPECT_LE(std::abs(t.w), kDefaultLimitShare * p.maxAngularSpeed + 1e-9) << kappa;
      EXPECT_LE(t.v + std::abs(t.w) * p.wheelBase / 2, kDefaultLimitShare * p.wheelSpeedLimit() + 1e-9)
          << kappa;
      fastest = std::max(fastest, t.v);
    }
    // And it uses the share: on the 40 m arc one of the three limits is reached.
    const double bound = std::min({kDefaultLimitShare * p.maxLinearSpeed,
                                   kDefaultLimitShare * p.wheelSpeedLimit() / (1 + kappa * p.wheelBase / 2),
                                   kappa > 0 ? kDefaultLimitShare * p.maxAngularSpeed / kappa : 1e9});
    EXPECT_NEAR(fastest, bound, 1e-6) << kappa;
  }
}

TEST(ReferenceTrajectory, StraightLineTakesTheTrapezoidTime) {
  RobotProfile p = pioneer3dxProfile();
  const double length = 4.0, vd = 0.5;
  const Curve line = sampleBlendedPolyline({{0, 0}, {length, 0}}, {0, 0}, 0.01);
  const ReferenceTrajectory ref = timeParameterise(line, p, vd);
  const double a = p.maxLinearAcceleration * kDefaultLimitShare;
  // Accelerate to v_d, cruise, brake: t = L / v_d + v_d / a.
  EXPECT_NEAR(ref.duration(), length / vd + vd / a, 1e-3);
  EXPECT_NEAR(ref.length(), length, 1e-9);
  const TrajectorySample mid = ref.at(ref.duration() / 2);
  EXPECT_NEAR(mid.x, length / 2, 1e-6);
  EXPECT_NEAR(mid.v, vd, 1e-9);
  EXPECT_EQ(ref.at(ref.duration() + 5).v, 0.0);
  EXPECT_NEAR(ref.at(ref.duration() + 5).x, length, 1e-12);
}

TEST(ReferenceTrajectory, RejectsANonPositiveSpeed) {
  const Curve line = sampleBlendedPolyline({{0, 0}, {1, 0}}, {0, 0}, 0.01);
  EXPECT_THROW(timeParameterise(line, pioneer3dxProfile(), 0.0), InputError);
  EXPECT_THROW(timeParameterise(line, pioneer3dxProfile(), -1.0), InputError);
}

}  // namespace
}  // namespace bd

namespace bd {
namespace {

TEST(ReferenceTrajectory, PivotStopsAndTurnsWithinTheLimits) {
  const RobotProfile p = pioneer3dxProfile();
  const Curve curve = sampleBlendedPolyline({{0, 0}, {2, 0}, {2, 2}}, {0, 0, 0}, 0.01);
  const ReferenceTrajectory ref = timeParameterise(curve, p, 0.5);
  // Find the pivot and check the stop.
  const auto& s = ref.samples();
  const auto it = std::find_if(s.begin(), s.end(), [](const auto& x) { return x.pivot; });
  ASSERT_NE(it, s.end());
  EXPECT_EQ(it->v, 0.0);
  EXPECT_EQ((it - 1)->v, 0.0);
  EXPECT_NEAR(it->theta - (it - 1)->theta, M_PI / 2, 1e-12);
  // Quarter turn: trapezoid at 80 % of 300 deg/s and 80 % of 100 deg/s^2 (a triangle here).
  const double alpha = kDefaultLimitShare * p.maxAngularAcceleration;
  EXPECT_NEAR(it->t - (it - 1)->t, 2 * std::sqrt(M_PI / 2 / alpha), 1e-9);
  // Sampled in time: heading continuous, turn rate and its change within the limits.
  const double dt = 0.001;
  double prevW = 0.0, prevTheta = ref.at(0).theta;
  for (double t = dt; t <= ref.duration(); t += dt) {
    const TrajectorySample r = ref.at(t);
    EXPECT_LE(std::abs(r.w), kDefaultLimitShare * p.maxAngularSpeed + 1e-9);
    EXPECT_LE(std::abs(r.w - prevW), alpha * dt * 1.01 + 1e-9) << t;
    EXPECT_LE(std::abs(r.theta - prevTheta), kDefaultLimitShare * p.maxAngularSpeed * dt + 1e-9);
    prevW = r.w;
    prevTheta = r.theta;
  }
  EXPECT_NEAR(ref.at(ref.duration()).theta, M_PI / 2, 1e-12);
}

}  // namespace
}  // namespace bd
