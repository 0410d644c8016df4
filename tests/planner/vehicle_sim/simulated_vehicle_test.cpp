// SPDX-License-Identifier: MIT
#include "planner/vehicle_sim/simulated_vehicle.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "planner/link/mission_items.h"
#include "planner/link/mission_uploader.h"
#include "planner/link/vehicle_telemetry.h"
#include "planner/map/map_io.h"
#include "planner/registry/planner_registry.h"
#include "tests/support/build_tree.h"
#include "tests/support/message_helpers.h"

namespace bd::mav {
namespace {

constexpr Millis kTick = 10;  // the simulator's QTimer period

template <typename T>
std::vector<T> only(const std::vector<Message>& messages) {
  std::vector<T> out;
  for (const Message& m : messages)
    if (const auto* t = std::get_if<T>(&m))
      out.push_back(*t);
  return out;
}

CommandLong command(std::uint16_t id, float param1 = 0, float param2 = 0) {
  return testing::commandTo(id, param1, param2);
}

// A workstation (MissionUploader, sysid 255 / compid 190) and the simulated vehicle, joined in
// memory at message level, on a fake clock ticking every 10 ms.
class Bench {
 public:
  explicit Bench(VehicleOptions options = {}) : vehicle(std::move(options)) {}

  // Passes messages both ways until neither side has anything more to say.
  void deliver() {
    for (;;) {
      std::vector<Message> toVehicle = uploader.takeOutbox();
      for (const Message& m : toVehicle)
        vehicle.handle(m, 255, 190, now);
      std::vector<Message> fromVehicle = vehicle.takeOutbox();
      for (const Message& m : fromVehicle) {
        received.push_back(m);
        uploader.handle(m, 1, 1, now);
      }
      for (const VehicleEvent& e : vehicle.takeEvents())
        events.push_back(e);
      if (toVehicle.empty() && fromVehicle.empty())
        return;
    }
  }

  void tick() {
    now += kTick;
    uploader.tick(now);
    vehicle.tick(now);
    deliver();
  }

  void runFor(Millis wall) {
    for (const Millis end = now + wall; now < end;)
      tick();
  }

  // Ticks until `done` or `limit` ms of wall time have passed; true when done.
  bool runUntil(const std::function<bool()>& done, Millis limit) {
    for (const Millis end = now + limit; now < end;) {
      if (done())
        return true;
      tick();
    }
    return done();
  }

  void upload(const std::vector<Point2>& waypoints) {
    uploader.start(missionFromWorldPath(waypoints, 1, 1), now);
    deliver();
    ASSERT_TRUE(runUntil([&] { return !uploader.busy(); }, 10'000));
    ASSERT_EQ(uploader.status().state, UploadState::Accepted) << describe(uploader.status());
  }

  // Sends the command now; the vehicle's COMMAND_ACK.
  CommandAck send(const CommandLong& c) {
    const std::size_t before = received.size();
    vehicle.handle(c, 255, 190, now);
    deliver();
    const std::vector<Message> answer(received.begin() + static_cast<std::ptrdiff_t>(before),
                                      received.end());
    const std::vector<CommandAck> acks = only<CommandAck>(answer);
    EXPECT_EQ(acks.size(), 1u);
    return acks.empty() ? CommandAck{} : acks.front();
  }

  bool finished() const { return vehicle.mode() == VehicleMode::Finished; }

  SimulatedVehicle vehicle;
  MissionUploader uploader;
  Millis now = 0;
  std::vector<Message> received;  // everything the vehicle sent, in order
  std::vector<VehicleEvent> events;
};

// A robot told it stands at the map frame's origin (otherwise it would be placed on the first
// waypoint of its first mission), so that it has a way to drive to the first waypoint.
VehicleOptions standingAtOrigin() {
  VehicleOptions options;
  options.initialPose = Pose2{0.0, 0.0, 0.0};
  return options;
}

// An L, a diagonal and a turn back: blended corners of several angles.
const std::vector<Point2> kRoute = {{1.0, 0.0}, {2.0, 0.0}, {2.0, 1.5}, {0.5, 2.0}, {0.5, 0.5}};

std::vector<std::uint16_t> reachedSeqs(const std::vector<Message>& messages) {
  std::vector<std::uint16_t> seqs;
  for (const MissionItemReached& r : only<MissionItemReached>(messages))
    seqs.push_back(r.seq);
  return seqs;
}

std::vector<std::uint16_t> allSeqs(std::size_t n) {
  std::vector<std::uint16_t> seqs(n);
  for (std::size_t i = 0; i < n; ++i)
    seqs[i] = static_cast<std::uint16_t>(i);
  return seqs;
}

TEST(SimulatedVehicle, DrivesTheUploadedMissionAndReportsEveryWaypointInOrder) {
  Bench bench(standingAtOrigin());
  bench.upload(kRoute);
  EXPECT_EQ(bench.vehicle.mission().size(), kRoute.size());
  const auto texts = only<StatusText>(bench.received);
  ASSERT_FALSE(texts.empty());
  EXPECT_EQ(texts.back().text, "Mission accepted: 5 waypoints");

  EXPECT_EQ(bench.send(command(MAV_CMD_MISSION_START)).result, MAV_RESULT_ACCEPTED);
  EXPECT_EQ(bench.vehicle.mode(), VehicleMode::Driving);
  // Where the robot was when each waypoint was reported.
  std::vector<double> distanceAtReport;
  std::size_t seen = 0;
  const bool done = bench.runUntil(
      [&] {
        const auto seqs = reachedSeqs(bench.received);
        for (; seen < seqs.size(); ++seen) {
          const Point2 wp = kRoute[seqs[seen]];
          const Pose2 p = bench.vehicle.pose();
          distanceAtReport.push_back(std::hypot(p.x - wp.x, p.y - wp.y));
        }
        return bench.finished();
      },
      120'000);
  ASSERT_TRUE(done);
  EXPECT_EQ(reachedSeqs(bench.received), allSeqs(kRoute.size()));
  // A blended corner's pass point is off the corner by at most a quarter of the blend's span
  // (0.25 |ua + ub| d, d <= 0.5 m here), plus the reach tolerance.
  for (double d : distanceAtReport)
    EXPECT_LT(d, 0.25 * std::sqrt(2.0) * 0.5 + 0.05);
  const Pose2 end = bench.vehicle.pose();
  EXPECT_LT(std::hypot(end.x - kRoute.back().x, end.y - kRoute.back().y), 0.01 + 1e-9);
  const MissionCurrent last = only<MissionCurrent>(bench.received).back();
  EXPECT_EQ(last.seq, kRoute.size() - 1);
  EXPECT_EQ(last.total, kRoute.size());
  EXPECT_EQ(last.missionState, 5);  // MISSION_STATE_COMPLETE
}

TEST(SimulatedVehicle, MissionCurrentFollowsTheWaypointBeingDrivenTo) {
  Bench bench;
  bench.upload(kRoute);
  bench.send(command(MAV_CMD_MISSION_START));
  ASSERT_TRUE(bench.runUntil([&] { return bench.finished(); }, 120'000));
  // While active, seq never goes back and, after each MISSION_ITEM_REACHED k, names k + 1.
  int lastSeq = -1;
  for (const Message& m : bench.received) {
    if (const auto* c = std::get_if<MissionCurrent>(&m); c && c->missionState == 3) {
      EXPECT_GE(c->seq, lastSeq);
      lastSeq = c->seq;
    }
    if (const auto* r = std::get_if<MissionItemReached>(&m); r && r->seq + 1u < kRoute.size())
      lastSeq = std::max(lastSeq, r->seq + 1);
  }
  EXPECT_EQ(lastSeq, static_cast<int>(kRoute.size()) - 1);
}

TEST(SimulatedVehicle, TelemetryRatesOverTenSeconds) {
  for (double factor : {1.0, 4.0}) {
    VehicleOptions options;
    options.speedFactor = factor;
    Bench bench(options);
    bench.upload(kRoute);
    bench.send(command(MAV_CMD_MISSION_START));
    bench.runFor(1'000);  // past the first messages, sent on the first tick
    const std::size_t from = bench.received.size();
    const Millis start = bench.now;
    bench.runFor(10'000);  // wall-clock ms: the rates are wall-clock rates at any speed factor
    ASSERT_EQ(bench.now - start, 10'000);
    const std::vector<Message> window(bench.received.begin() + static_cast<std::ptrdiff_t>(from),
                                      bench.received.end());
    EXPECT_EQ(only<Heartbeat>(window).size(), 10u) << factor;
    EXPECT_EQ(only<Odometry>(window).size(), 100u) << factor;
    EXPECT_EQ(only<LocalPositionNed>(window).size(), 100u) << factor;
    // At least the 1 Hz ones, more where the waypoint changed.
    EXPECT_GE(only<MissionCurrent>(window).size(), 10u) << factor;
    const Heartbeat h = only<Heartbeat>(window).back();
    EXPECT_EQ(h.type, MAV_TYPE_GROUND_ROVER);
    EXPECT_EQ(h.autopilot, MAV_AUTOPILOT_GENERIC);
  }
}

TEST(SimulatedVehicle, OdometryIsThePoseInLocalNed) {
  Bench bench;
  bench.upload(kRoute);
  bench.send(command(MAV_CMD_MISSION_START));
  bench.runFor(5'000);
  const Odometry o = only<Odometry>(bench.received).back();  // sent at this tick, after the physics
  const Pose2 p = bench.vehicle.pose();
  EXPECT_EQ(o.frameId, MAV_FRAME_LOCAL_NED);
  EXPECT_EQ(o.childFrameId, 12);  // MAV_FRAME_BODY_FRD
  EXPECT_NEAR(o.x, p.y, 1e-5);    // north = map y
  EXPECT_NEAR(o.y, p.x, 1e-5);    // east = map x
  const double yaw = 2 * std::atan2(o.q[3], o.q[0]);
  EXPECT_NEAR(wrapAngle(mapThetaFromNedYaw(yaw) - p.theta), 0.0, 1e-5);
  EXPECT_NEAR(o.vx, bench.vehicle.velocity().v, 1e-6);
  EXPECT_NEAR(o.yawspeed, -bench.vehicle.velocity().w, 1e-6);
  EXPECT_GT(o.vx, 0.1);  // it was driving
  const LocalPositionNed l = only<LocalPositionNed>(bench.received).back();
  EXPECT_NEAR(l.vx, o.vx * std::sin(p.theta), 1e-5);  // north
  EXPECT_NEAR(l.vy, o.vx * std::cos(p.theta), 1e-5);  // east
  EXPECT_EQ(l.timeBootMs, o.timeUsec / 1000);
}

TEST(SimulatedVehicle, HeartbeatSaysArmedAndActiveWhileDriving) {
  Bench bench;
  bench.upload(kRoute);
  bench.tick();
  ASSERT_FALSE(only<Heartbeat>(bench.received).empty());
  Heartbeat h = only<Heartbeat>(bench.received).back();
  EXPECT_EQ(h.baseMode & 128, 0);
  EXPECT_EQ(h.systemStatus, MAV_STATE_STANDBY);
  bench.send(command(MAV_CMD_MISSION_START));
  bench.runFor(1'000);
  h = only<Heartbeat>(bench.received).back();
  EXPECT_EQ(h.baseMode & 128, 128);
  EXPECT_EQ(h.systemStatus, MAV_STATE_ACTIVE);
  bench.send(command(MAV_CMD_COMPONENT_ARM_DISARM, 0, kForceDisarmMagic));
  bench.runFor(1'000);
  h = only<Heartbeat>(bench.received).back();
  EXPECT_EQ(h.baseMode & 128, 0);
  EXPECT_EQ(h.systemStatus, MAV_STATE_EMERGENCY);
}

// Driving, then a command that brakes: how long and how far, and the speeds it began from.
struct Braking {
  double v0 = 0, w0 = 0;
  double time = 0;      // s of simulated time until v = w = 0
  double distance = 0;  // m travelled meanwhile
};

Braking brakeWith(Bench& bench, const CommandLong& c) {
  Braking b;
  b.v0 = bench.vehicle.velocity().v;
  b.w0 = bench.vehicle.velocity().w;
  const double t0 = bench.vehicle.simulatedTime();
  EXPECT_EQ(bench.send(c).result, MAV_RESULT_ACCEPTED);
  Pose2 last = bench.vehicle.pose();
  EXPECT_TRUE(bench.runUntil(
      [&] {
        const Pose2 p = bench.vehicle.pose();
        b.distance += std::hypot(p.x - last.x, p.y - last.y);
        last = p;
        const VelocityCommand v = bench.vehicle.velocity();
        return v.v == 0.0 && v.w == 0.0;
      },
      10'000));
  b.time = bench.vehicle.simulatedTime() - t0;
  return b;
}

// The least time and the most distance the profile's acceleration limits allow from (v0, w0).
void expectWithinTheBrakingLimits(const Braking& b) {
  const RobotProfile p = pioneer3dxProfile();
  const double minTime =
      std::max(std::abs(b.v0) / p.maxLinearAcceleration, std::abs(b.w0) / p.maxAngularAcceleration);
  EXPECT_GT(std::abs(b.v0), 0.1);  // it was moving
  EXPECT_LE(b.time, minTime + 2 * kPhysicsStep);
  EXPECT_GE(b.time, minTime - kPhysicsStep);  // and did not stop harder than the limits allow
  // Constant deceleration from v0 over the braking time, one step of slack.
  EXPECT_LE(b.distance, std::abs(b.v0) * (b.time / 2 + kPhysicsStep) + 1e-9);
  EXPECT_GE(b.distance,
            b.v0 * b.v0 / (2 * p.maxLinearAcceleration) - std::abs(b.v0) * kPhysicsStep);
}

TEST(SimulatedVehicle, PauseBrakesAtTheLimitsAndContinueFinishes) {
  Bench bench;
  bench.upload(kRoute);
  bench.send(command(MAV_CMD_MISSION_START));
  bench.runFor(4'000);
  const Braking b = brakeWith(bench, command(MAV_CMD_DO_PAUSE_CONTINUE, 0));
  expectWithinTheBrakingLimits(b);
  EXPECT_EQ(bench.vehicle.mode(), VehicleMode::Paused);
  const Pose2 held = bench.vehicle.pose();
  bench.runFor(3'000);
  EXPECT_EQ(bench.vehicle.pose().x, held.x);
  EXPECT_EQ(bench.vehicle.pose().y, held.y);
  EXPECT_EQ(only<MissionCurrent>(bench.received).back().missionState, 4);  // PAUSED

  EXPECT_EQ(bench.send(command(MAV_CMD_DO_PAUSE_CONTINUE, 1)).result, MAV_RESULT_ACCEPTED);
  ASSERT_TRUE(bench.runUntil([&] { return bench.finished(); }, 120'000));
  EXPECT_EQ(reachedSeqs(bench.received), allSeqs(kRoute.size()));  // each once, in order
  const Pose2 end = bench.vehicle.pose();
  EXPECT_LT(std::hypot(end.x - kRoute.back().x, end.y - kRoute.back().y), 0.01 + 1e-9);
}

TEST(SimulatedVehicle, StopBrakesAtTheLimitsHoldsAndEndsTheMission) {
  Bench bench;
  bench.upload(kRoute);
  bench.send(command(MAV_CMD_MISSION_START));
  bench.runFor(3'000);
  const Braking b = brakeWith(bench, command(MAV_CMD_COMPONENT_ARM_DISARM, 0));
  expectWithinTheBrakingLimits(b);
  EXPECT_EQ(bench.vehicle.mode(), VehicleMode::Holding);
  EXPECT_FALSE(bench.vehicle.armed());
  // The mission ended: continue is refused, a new start drives it again from the first item.
  EXPECT_EQ(bench.send(command(MAV_CMD_DO_PAUSE_CONTINUE, 1)).result, MAV_RESULT_DENIED);
  EXPECT_EQ(bench.send(command(MAV_CMD_MISSION_START)).result, MAV_RESULT_ACCEPTED);
  EXPECT_TRUE(bench.vehicle.armed());
  EXPECT_EQ(bench.vehicle.currentWaypoint(), 0);
}

TEST(SimulatedVehicle, EmergencyStopZeroesTheWheelsAtTheNextStep) {
  Bench bench;
  bench.upload(kRoute);
  bench.send(command(MAV_CMD_MISSION_START));
  bench.runFor(3'000);
  ASSERT_GT(bench.vehicle.velocity().v, 0.1);
  const Pose2 at = bench.vehicle.pose();
  EXPECT_EQ(bench.send(command(MAV_CMD_COMPONENT_ARM_DISARM, 0, kForceDisarmMagic)).result,
            MAV_RESULT_ACCEPTED);
  bench.tick();  // one step later: not moved at all
  EXPECT_EQ(bench.vehicle.velocity().v, 0.0);
  EXPECT_EQ(bench.vehicle.velocity().w, 0.0);
  EXPECT_EQ(bench.vehicle.pose().x, at.x);
  EXPECT_EQ(bench.vehicle.pose().y, at.y);
  EXPECT_EQ(bench.vehicle.pose().theta, at.theta);
  EXPECT_EQ(bench.vehicle.mode(), VehicleMode::EmergencyStopped);
  bench.runFor(2'000);
  EXPECT_EQ(bench.vehicle.mode(), VehicleMode::EmergencyStopped);
  EXPECT_EQ(bench.send(command(MAV_CMD_DO_PAUSE_CONTINUE, 1)).result, MAV_RESULT_DENIED);
  EXPECT_EQ(bench.send(command(MAV_CMD_MISSION_START)).result, MAV_RESULT_ACCEPTED);
  EXPECT_EQ(bench.vehicle.mode(), VehicleMode::Driving);
}

// Wall-clock ms from the start command to the end of the mission, and where it ended.
std::pair<Millis, Pose2> driveWithSpeedFactor(double factor) {
  VehicleOptions options;
  options.speedFactor = factor;
  Bench bench(options);
  bench.upload(kRoute);
  bench.send(command(MAV_CMD_MISSION_START));
  const Millis start = bench.now;
  EXPECT_TRUE(bench.runUntil([&] { return bench.finished(); }, 120'000));
  return {bench.now - start, bench.vehicle.pose()};
}

TEST(SimulatedVehicle, SpeedFactorFourReachesTheGoalInAQuarterOfTheWallTime) {
  const auto [wall1, end1] = driveWithSpeedFactor(1.0);
  const auto [wall4, end4] = driveWithSpeedFactor(4.0);
  EXPECT_GT(wall1, 10'000);
  EXPECT_NEAR(static_cast<double>(wall4), wall1 / 4.0, kTick);  // within one tick
  // The same physics steps from the start: the same path, only faster.
  EXPECT_DOUBLE_EQ(end4.x, end1.x);
  EXPECT_DOUBLE_EQ(end4.y, end1.y);
}

TEST(SimulatedVehicle, SameMessagesAndClockGiveTheSamePoses) {
  std::vector<std::vector<Pose2>> runs;
  for (int run = 0; run < 2; ++run) {
    Bench bench;
    bench.upload(kRoute);
    bench.send(command(MAV_CMD_MISSION_START));
    std::vector<Pose2> poses;
    for (int i = 0; i < 1500; ++i) {
      bench.tick();
      if (i == 700)
        bench.send(command(MAV_CMD_DO_PAUSE_CONTINUE, 0));
      if (i == 900)
        bench.send(command(MAV_CMD_DO_PAUSE_CONTINUE, 1));
      poses.push_back(bench.vehicle.pose());
    }
    runs.push_back(poses);
  }
  ASSERT_EQ(runs[0].size(), runs[1].size());
  for (std::size_t i = 0; i < runs[0].size(); ++i) {
    ASSERT_EQ(runs[0][i].x, runs[1][i].x) << i;
    ASSERT_EQ(runs[0][i].y, runs[1][i].y) << i;
    ASSERT_EQ(runs[0][i].theta, runs[1][i].theta) << i;
  }
}

TEST(SimulatedVehicle, StartWithoutAMissionIsDeniedWithAReason) {
  Bench bench;
  bench.tick();
  EXPECT_EQ(bench.send(command(MAV_CMD_MISSION_START)).result, MAV_RESULT_DENIED);
  EXPECT_EQ(only<StatusText>(bench.received).back().text, "Start denied: no mission");
  ASSERT_FALSE(bench.events.empty());
  EXPECT_EQ(bench.events.back().kind, VehicleEvent::Kind::Refused);
  EXPECT_EQ(bench.vehicle.mode(), VehicleMode::Idle);
  EXPECT_EQ(bench.send(command(MAV_CMD_DO_PAUSE_CONTINUE, 0)).result, MAV_RESULT_DENIED);
  EXPECT_EQ(bench.send(command(12345)).result, MAV_RESULT_UNSUPPORTED);
}

TEST(SimulatedVehicle, StartWhileDrivingIsRejectedButAResentStartIsAnsweredAgain) {
  Bench bench;
  bench.upload(kRoute);
  CommandLong start = command(MAV_CMD_MISSION_START);
  EXPECT_EQ(bench.send(start).result, MAV_RESULT_ACCEPTED);
  bench.runFor(2'000);
  const int current = bench.vehicle.currentWaypoint();
  // Its ACK was lost, the client sends it again: the same answer, the mission goes on.
  start.confirmation = 1;
  EXPECT_EQ(bench.send(start).result, MAV_RESULT_ACCEPTED);
  EXPECT_EQ(bench.vehicle.currentWaypoint(), current);
  start.confirmation = 0;  // a new start while driving
  EXPECT_EQ(bench.send(start).result, MAV_RESULT_TEMPORARILY_REJECTED);
}

TEST(SimulatedVehicle, AStartFromStandingStillFacingAwayTurnsOnTheSpotFirst) {
  VehicleOptions options;
  options.initialPose = {0.0, 0.0, M_PI};  // facing away from the first waypoint
  Bench bench(options);
  bench.upload(kRoute);
  bench.send(command(MAV_CMD_MISSION_START));
  double mostSideways = 0.0;
  for (int i = 0; i < 300; ++i) {  // the first 3 s
    bench.tick();
    mostSideways = std::max(mostSideways, std::abs(bench.vehicle.pose().y));
  }
  EXPECT_LT(mostSideways, 1e-3);  // turned in place, then drove along the x axis
  EXPECT_NEAR(wrapAngle(bench.vehicle.pose().theta), 0.0, 0.02);
}

// Where the robot stands before its first start (PROTOCOL.md, "Where the robot starts").

// The map-frame position the last ODOMETRY reported (what the station draws).
Point2 reportedPosition(const std::vector<Message>& received) {
  const Odometry o = only<Odometry>(received).back();
  return {o.y, o.x};  // east, north
}

void expectPose(const Pose2& p, double x, double y, double theta) {
  EXPECT_NEAR(p.x, x, 1e-12);
  EXPECT_NEAR(p.y, y, 1e-12);
  EXPECT_NEAR(p.theta, theta, 1e-12);
}

bool saidPlaced(const std::vector<VehicleEvent>& events, const std::string& text) {
  return std::any_of(events.begin(), events.end(), [&](const VehicleEvent& e) {
    return e.kind == VehicleEvent::Kind::Placed && e.text == text;
  });
}

TEST(SimulatedVehicle, WithoutAStartPoseItIsPlacedOnTheFirstMissionsFirstWaypointFacingTheNext) {
  Bench bench;  // no initialPose, no initialPosition
  bench.runFor(500);
  expectPose(bench.vehicle.pose(), 0.0, 0.0, 0.0);  // nowhere better to stand yet
  // Waypoint 1 is within 2 cm of waypoint 0 (where the robot will stand): it faces waypoint 2.
  const std::vector<Point2> route = {{3.0, 4.0}, {3.01, 4.0}, {3.0, 6.0}, {5.0, 6.0}};
  bench.upload(route);
  expectPose(bench.vehicle.pose(), 3.0, 4.0, M_PI / 2);
  EXPECT_TRUE(saidPlaced(bench.events, "Placed at (3.00, 4.00) facing 90 deg"));
  bench.runFor(200);
  EXPECT_NEAR(distance(reportedPosition(bench.received), {3.0, 4.0}), 0.0, 1e-4);
  // Only the first mission places it: another upload before the start leaves it standing.
  bench.upload({{-1.0, -1.0}, {-2.0, -1.0}});
  bench.upload(route);
  expectPose(bench.vehicle.pose(), 3.0, 4.0, M_PI / 2);
  EXPECT_EQ(
      std::count_if(bench.events.begin(), bench.events.end(),
                    [](const VehicleEvent& e) { return e.kind == VehicleEvent::Kind::Placed; }),
      1);
  ASSERT_EQ(bench.send(command(MAV_CMD_MISSION_START)).result, MAV_RESULT_ACCEPTED);
  double mostSideways = 0.0;  // no turn on the spot: it sets off up x = 3 at once
  for (int i = 0; i < 200; ++i) {
    bench.tick();
    mostSideways = std::max(mostSideways, std::abs(bench.vehicle.pose().x - 3.0));
  }
  EXPECT_LT(mostSideways, 1e-3);
  EXPECT_GT(bench.vehicle.pose().y, 4.05);
  ASSERT_TRUE(bench.runUntil([&] { return bench.finished(); }, 60'000));
  EXPECT_EQ(reachedSeqs(bench.received), allSeqs(route.size()));
}

// The reported problem: on maps/map4.yaml a robot at (0, 0) (the image's lower-left corner) was
// denied "robot (0.00, 0.00) off the map". With the map's start it stands there instead.
TEST(SimulatedVehicle, AMapsStartIsWhereItStandsAndTheFirstMissionTurnsItToFaceItsFirstWaypoint) {
  const LoadedMap loaded = loadMap(test::sourceDir() + "/maps/map4.yaml");
  ASSERT_TRUE(loaded.start);
  const Point2 start = loaded.grid.toWorld(*loaded.start);
  // A path from the map's start (0.05 mm off it, as after the 0.1 mm encoding), then down the map
  // (map -y, towards the goal), then right; and one that begins elsewhere.
  const std::vector<Point2> fromStart = {start + Point2{0.00005, 0.0}, start + Point2{0.0, -0.5},
                                         start + Point2{0.4, -0.5}};
  const std::vector<Point2> elsewhere = {start + Point2{-0.3, -0.3}, start + Point2{0.0, -0.6}};
  for (const auto& [route, theta] : {std::pair{fromStart, -M_PI / 2}, {elsewhere, -3 * M_PI / 4}}) {
    VehicleOptions options;
    options.map = loaded.grid;
    options.initialPosition = start;
    Bench bench(options);
    bench.runFor(200);
    expectPose(bench.vehicle.pose(), start.x, start.y, 0.0);
    EXPECT_NEAR(distance(reportedPosition(bench.received), start), 0.0, 1e-4);
    bench.upload(route);
    EXPECT_NEAR(bench.vehicle.pose().x, start.x, 1e-12);  // not moved, only turned
    EXPECT_NEAR(bench.vehicle.pose().y, start.y, 1e-12);
    EXPECT_NEAR(bench.vehicle.pose().theta, theta, 1e-9);
    ASSERT_EQ(bench.send(command(MAV_CMD_MISSION_START)).result, MAV_RESULT_ACCEPTED)
        << (bench.events.empty() ? "" : bench.events.back().text);
    ASSERT_TRUE(bench.runUntil([&] { return bench.finished(); }, 60'000));
    EXPECT_EQ(reachedSeqs(bench.received), allSeqs(route.size()));
  }
}

TEST(SimulatedVehicle, AGivenStartPoseIsKeptWhenTheFirstMissionArrives) {
  VehicleOptions options;
  options.initialPose = Pose2{0.5, -0.25, 1.0};
  options.initialPosition = Point2{7.0, 7.0};  // initialPose wins
  Bench bench(options);
  bench.upload(kRoute);
  expectPose(bench.vehicle.pose(), 0.5, -0.25, 1.0);
  EXPECT_TRUE(std::none_of(bench.events.begin(), bench.events.end(), [](const VehicleEvent& e) {
    return e.kind == VehicleEvent::Kind::Placed;
  }));
}

TEST(SimulatedVehicle, WithAMapTheCornersKeepTheirClearance) {
  // 4 x 4 m at 0.05 m per pixel; two obstacle pixels inside the route's left turn at (2, 0.5),
  // 0.1 m from both legs, where the full blend (from (1.25, 0.5) to (2, 1.25)) would pass.
  OccupancyGrid grid(80, 80, 0.05);
  const double x0 = 1.85, x1 = 1.90, y0 = 0.60, y1 = 0.70;
  for (int c = 0; c < grid.width(); ++c)
    for (int r = 0; r < grid.height(); ++r) {
      const Point2 w = grid.toWorld(centreOf({c, r}));
      if (w.x > x0 && w.x < x1 && w.y > y0 && w.y < y1)
        grid.setState(c, r, CellState::Occupied);
    }
  ASSERT_EQ(grid.count(CellState::Occupied), 2u);
  const std::vector<Point2> route = {{2.0, 0.5}, {2.0, 3.0}};
  const auto closestToObstacle = [&](bool withMap) {
    VehicleOptions options;
    options.initialPose = {0.5, 0.5, 0.0};
    if (withMap)
      options.map = grid;
    Bench bench(options);
    bench.upload(route);
    EXPECT_EQ(bench.send(command(MAV_CMD_MISSION_START)).result, MAV_RESULT_ACCEPTED);
    double closest = 1e9;
    EXPECT_TRUE(bench.runUntil(
        [&] {
          const Pose2 p = bench.vehicle.pose();
          const double dx = std::max({x0 - p.x, 0.0, p.x - x1});
          const double dy = std::max({y0 - p.y, 0.0, p.y - y1});
          closest = std::min(closest, std::hypot(dx, dy));
          return bench.finished();
        },
        60'000));
    EXPECT_EQ(reachedSeqs(bench.received), allSeqs(route.size()));
    return closest;
  };
  const double blind = closestToObstacle(false);
  const double seeing = closestToObstacle(true);
  std::printf("closest to the obstacle: without the map %.4f m, with it %.4f m\n", blind, seeing);
  EXPECT_LT(blind, 0.02);  // the full blend drives over the obstacle's edge
  // With the map the blend keeps the corner's own clearance (0.1 m from the legs, less half a
  // pixel for the clearance map's pixel centres).
  EXPECT_GT(seeing, 0.07);
}

TEST(SimulatedVehicle, APauseJustBeforeAWaypointDoesNotTurnBackToIt) {
  Bench bench(standingAtOrigin());
  const std::vector<Point2> line = {{1.0, 0.0}, {2.0, 0.0}, {3.0, 0.0}};
  bench.upload(line);
  bench.send(command(MAV_CMD_MISSION_START));
  ASSERT_TRUE(bench.runUntil([&] { return bench.vehicle.pose().x >= 0.95; }, 20'000));
  ASSERT_GT(bench.vehicle.velocity().v, 0.3);  // it will brake past x = 1
  bench.send(command(MAV_CMD_DO_PAUSE_CONTINUE, 0));
  ASSERT_TRUE(bench.runUntil([&] { return bench.vehicle.velocity().v == 0.0; }, 5'000));
  EXPECT_GT(bench.vehicle.pose().x, 1.05);  // beyond the waypoint and its tolerance
  EXPECT_EQ(reachedSeqs(bench.received), std::vector<std::uint16_t>{0});
  EXPECT_EQ(bench.vehicle.currentWaypoint(), 1);
  bench.send(command(MAV_CMD_DO_PAUSE_CONTINUE, 1));
  double x = bench.vehicle.pose().x;
  ASSERT_TRUE(bench.runUntil(
      [&] {
        EXPECT_GE(bench.vehicle.pose().x, x - 1e-9);  // never back towards waypoint 0
        x = bench.vehicle.pose().x;
        return bench.finished();
      },
      60'000));
  EXPECT_EQ(reachedSeqs(bench.received), allSeqs(line.size()));
}

// Planned paths on a paper map, sent as pixel paths: the product's own and grid A*'s (8-connected
// moves, some of them dropped by the smoothing's simplification), every waypoint reported.
TEST(SimulatedVehicle, DrivesPlannedPathsOnAPaperMap) {
  const LoadedMap loaded = loadMap(test::sourceDir() + "/maps/map3.yaml");
  for (const char* planner : {"bulldozer", "astar"}) {
    SCOPED_TRACE(planner);
    Problem problem;
    problem.map = std::make_shared<const OccupancyGrid>(loaded.grid);
    problem.start = *loaded.start;
    problem.goal = *loaded.goal;
    problem.parameters.set("robot-radius", "0.1");  // what map3's narrowest passage allows
    const Result plan = makePlanner(planner)->solve(problem, StopCondition::never());
    ASSERT_TRUE(plan.ok()) << plan.message;
    const std::vector<MissionItemInt> mission = missionFromPixelPath(loaded.grid, plan.path, 1, 1);
    ASSERT_GT(mission.size(), 5u);

    VehicleOptions options;
    options.map = loaded.grid;
    const Point2 start = loaded.grid.toWorld(problem.start);
    options.initialPose = {start.x, start.y, 0.0};
    Bench bench(options);
    bench.uploader.start(mission, bench.now);
    bench.deliver();
    ASSERT_EQ(bench.uploader.status().state, UploadState::Accepted);
    ASSERT_EQ(bench.send(command(MAV_CMD_MISSION_START)).result, MAV_RESULT_ACCEPTED);
    bool alwaysFree = true;
    ASSERT_TRUE(bench.runUntil(
        [&] {
          const Pose2 p = bench.vehicle.pose();
          alwaysFree = alwaysFree && loaded.grid.isFree(loaded.grid.toPixel({p.x, p.y}));
          return bench.finished();
        },
        600'000));
    EXPECT_TRUE(alwaysFree);
    EXPECT_EQ(reachedSeqs(bench.received), allSeqs(mission.size()));
    const Point2 goal = loaded.grid.toWorld(problem.goal);
    const Pose2 end = bench.vehicle.pose();
    EXPECT_LT(std::hypot(end.x - goal.x, end.y - goal.y), 0.01 + 1e-4);  // + the 0.1 mm encoding
    std::printf("map3, %s: %zu waypoints, %.1f s simulated\n", planner, mission.size(),
                bench.vehicle.simulatedTime());
  }
}

// The benchmark size: 1,000 waypoints on a circle of 2 m (1.26 cm apart), no map. The
// simplification keeps the robot from stopping or crawling at every vertex.
TEST(SimulatedVehicle, DrivesAThousandWaypointCircleSmoothly) {
  std::vector<Point2> circle;
  const int n = 1000;
  for (int i = 1; i <= n; ++i) {
    const double phi = 2 * M_PI * i / n;
    circle.push_back({2 * std::sin(phi), 2 * (1 - std::cos(phi))});
  }
  Bench bench;
  bench.upload(circle);
  ASSERT_EQ(bench.vehicle.mission().size(), 1000u);
  bench.send(command(MAV_CMD_MISSION_START));
  const Millis start = bench.now;
  int stops = 0;
  bool moving = false;
  ASSERT_TRUE(bench.runUntil(
      [&] {
        const bool now = bench.vehicle.velocity().v > 0.05;
        stops += moving && !now ? 1 : 0;
        moving = now;
        return bench.finished();
      },
      120'000));
  EXPECT_EQ(reachedSeqs(bench.received), allSeqs(circle.size()));
  EXPECT_EQ(stops, 1);  // only at the end
  // 4 pi m at 0.4 m/s is 31.4 s; speeding up and slowing down add one, and the blended polygon's
  // curvature changes (0.5 to 0.7 1/m and back at every corner) slow it a little: within 1.25x.
  const Millis wall = bench.now - start;
  std::printf("1000-waypoint circle: %.2f s\n", wall / 1000.0);
  EXPECT_LT(wall, 1.25 * 31'416);
  const Pose2 end = bench.vehicle.pose();
  EXPECT_LT(std::hypot(end.x - circle.back().x, end.y - circle.back().y), 0.01 + 1e-9);
}

}  // namespace
}  // namespace bd::mav
